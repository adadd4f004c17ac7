// The grid's kept worker threads (core/src/map/WorkerPool.h): every part of every run exactly
// once, on the caller and the same workers each time, exceptions passed back, sleepers woken.

#include <QtTest>

#include <array>
#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "../../../core/src/map/WorkerPool.h"

using namespace pvgrid;

class TestWorkerPool : public QObject {
  Q_OBJECT
 private slots:
  void runsEveryPartOnceInEveryRun() {
    detail::WorkerPool pool;
    // Thread counts that grow and shrink, so some runs leave workers out.
    const std::array<int, 6> counts{2, 3, 2, 4, 1, 3};
    for (int run = 0; run < 6000; ++run) {
      const int threads = counts[run % counts.size()];
      std::array<std::atomic<int>, 4> calls{};
      pool.run(threads, [&](int t) { calls[t].fetch_add(1, std::memory_order_relaxed); });
      for (int t = 0; t < 4; ++t) {
        if (calls[t].load() != (t < threads ? 1 : 0))
          QFAIL(qPrintable(QString("run %1 with %2 threads called part %3 %4 times")
                               .arg(run)
                               .arg(threads)
                               .arg(t)
                               .arg(calls[t].load())));
      }
    }
    QCOMPARE(pool.workerCount(), 3);
  }

  void callerRunsPartZeroAndWorkersAreKept() {
    detail::WorkerPool pool;
    std::set<std::thread::id> workers;
    for (int run = 0; run < 50; ++run) {
      std::array<std::thread::id, 3> ids;
      pool.run(3, [&](int t) { ids[t] = std::this_thread::get_id(); });
      QCOMPARE(ids[0], std::this_thread::get_id());
      QVERIFY(ids[1] != ids[0] && ids[2] != ids[0] && ids[1] != ids[2]);
      workers.insert(ids[1]);
      workers.insert(ids[2]);
    }
    QCOMPARE(workers.size(), std::size_t(2));  // no new thread after the first run
  }

  void workersResultsAreVisibleToTheCaller() {
    detail::WorkerPool pool;
    std::vector<long> sums(2, 0);
    for (int run = 0; run < 1000; ++run) {
      pool.run(2, [&](int t) { sums[t] += run; });  // plain writes: the run orders them
      QCOMPARE(sums[1], sums[0]);
    }
    QCOMPARE(sums[1], 999L * 1000 / 2);
  }

  void sleepingWorkersWakeForTheNextRun() {
    detail::WorkerPool pool;
    for (int run = 0; run < 5; ++run) {
      std::atomic<int> calls{0};
      pool.run(2, [&](int) { calls.fetch_add(1); });
      QCOMPARE(calls.load(), 2);
      // Longer than a worker spins, so it is asleep when the next run starts.
      std::this_thread::sleep_for(std::chrono::milliseconds(3));
    }
  }

  void poolsStopWhileTheirWorkersSpin() {
    // Destroyed right after a run, while the worker still spins for the next phase (a grid made
    // for one query); and destroyed before any run.
    for (int i = 0; i < 100; ++i) {
      detail::WorkerPool pool;
      std::atomic<int> calls{0};
      pool.run(2, [&](int) { calls.fetch_add(1); });
      QCOMPARE(calls.load(), 2);
    }
    detail::WorkerPool unused;
    QCOMPARE(unused.workerCount(), 0);
  }

  void workerExceptionReachesTheCallerAndThePoolGoesOn() {
    detail::WorkerPool pool;
    bool thrown = false;
    try {
      pool.run(2, [](int t) {
        if (t == 1)
          throw std::runtime_error("worker failed");
      });
    } catch (const std::runtime_error& e) {
      thrown = QString(e.what()) == "worker failed";
    }
    QVERIFY(thrown);
    thrown = false;
    try {
      pool.run(2, [](int t) {
        if (t == 0)
          throw std::invalid_argument("caller failed");
      });
    } catch (const std::invalid_argument&) {
      thrown = true;
    }
    QVERIFY(thrown);
    std::atomic<int> calls{0};
    pool.run(2, [&](int) { calls.fetch_add(1); });
    QCOMPARE(calls.load(), 2);
  }
};

QTEST_APPLESS_MAIN(TestWorkerPool)
#include "TestWorkerPool.moc"
