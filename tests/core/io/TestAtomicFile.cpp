#include <QtTest>

#include <filesystem>
#include <stdexcept>

#include "IoTestMain.h"
#include "IoTestSupport.h"
#include "TestData.h"
#include "pvgrid/io/AtomicFile.h"

using namespace pvgrid;

namespace {

std::size_t fileCount(const std::string& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder))
    ++n;
  return n;
}

}  // namespace

class TestAtomicFile : public QObject {
  Q_OBJECT
 private slots:
  void replacesTheFile() {
    const std::string dir = test::temporaryDirectory("atomic-replace");
    test::writeText(dir + "/f.txt", "old");
    writeFileAtomically(dir + "/f.txt", [](std::ostream& out) { out << "new"; });
    QCOMPARE(test::readBytes(dir + "/f.txt"), std::string("new"));
    QCOMPARE(fileCount(dir), std::size_t(1));
  }
  void failureKeepsTheOldFileAndLeavesNoTemporary() {
    const std::string dir = test::temporaryDirectory("atomic-failure");
    test::writeText(dir + "/f.txt", "old");
    QVERIFY_EXCEPTION_THROWN(writeFileAtomically(dir + "/f.txt",
                                                 [](std::ostream& out) {
                                                   out << "half";
                                                   throw std::runtime_error("writer failed");
                                                 }),
                             std::runtime_error);
    QCOMPARE(test::readBytes(dir + "/f.txt"), std::string("old"));
    QCOMPARE(fileCount(dir), std::size_t(1));
  }
  void missingFolderIsAFileError() {
    const std::string dir = test::temporaryDirectory("atomic-missing");
    QVERIFY_EXCEPTION_THROWN(
        writeFileAtomically(dir + "/no/such/f.txt", [](std::ostream& out) { out << "x"; }),
        FileError);
    QVERIFY_EXCEPTION_THROWN(writeFileAtomically(dir, [](std::ostream& out) { out << "x"; }),
                             FileError);
  }
  void aFileWhereTheFolderShouldBeIsNamedAsSuch() {
    const std::string dir = test::temporaryDirectory("atomic-not-folder");
    test::writeText(dir + "/plain", "x");
    const auto message = [](const std::string& path) {
      try {
        writeFileAtomically(path, [](std::ostream& out) { out << "y"; });
      } catch (const FileError& e) {
        return std::string(e.what());
      }
      return std::string();
    };
    QVERIFY(message(dir + "/plain/f.txt").find("'" + dir + "/plain' is a file, not a folder") !=
            std::string::npos);
    QVERIFY(message(dir + "/none/f.txt").find("folder '" + dir + "/none' does not exist") !=
            std::string::npos);
    QCOMPARE(test::readBytes(dir + "/plain"), std::string("x"));
  }
  void aSetChangesNoTargetUntilItIsCommitted() {
    const std::string dir = test::temporaryDirectory("atomic-set");
    test::writeText(dir + "/a.txt", "old a");
    test::writeText(dir + "/b.txt", "old b");
    {
      // The third file fails: the set is dropped, both targets keep their content.
      AtomicFileSet set;
      set.stage(dir + "/a.txt", [](std::ostream& out) { out << "new a"; });
      set.stageByPath(dir + "/b.txt",
                      [](const std::string& temp) { test::writeText(temp, "new b"); });
      QVERIFY_EXCEPTION_THROWN(
          set.stage(dir + "/c.txt", [](std::ostream&) { throw std::runtime_error("c"); }),
          std::runtime_error);
      QCOMPARE(test::readBytes(dir + "/a.txt"), std::string("old a"));
    }
    QCOMPARE(test::readBytes(dir + "/a.txt"), std::string("old a"));
    QCOMPARE(test::readBytes(dir + "/b.txt"), std::string("old b"));
    QCOMPARE(fileCount(dir), std::size_t(2));
    // A folder in the way of a target is refused when it is staged.
    std::filesystem::create_directory(dir + "/d.txt");
    {
      AtomicFileSet set;
      set.stage(dir + "/a.txt", [](std::ostream& out) { out << "new a"; });
      QVERIFY_EXCEPTION_THROWN(set.stage(dir + "/d.txt", [](std::ostream& out) { out << "d"; }),
                               FileError);
    }
    QCOMPARE(test::readBytes(dir + "/a.txt"), std::string("old a"));
    std::filesystem::remove(dir + "/d.txt");
    // Committed: every target replaced, no temporary left.
    AtomicFileSet set;
    set.stage(dir + "/a.txt", [](std::ostream& out) { out << "new a"; });
    set.stage(dir + "/c.txt", [](std::ostream& out) { out << "new c"; });
    set.commit();
    QCOMPARE(test::readBytes(dir + "/a.txt"), std::string("new a"));
    QCOMPARE(test::readBytes(dir + "/b.txt"), std::string("old b"));
    QCOMPARE(test::readBytes(dir + "/c.txt"), std::string("new c"));
    QCOMPARE(fileCount(dir), std::size_t(3));
  }
  void byPathVariantRenamesWhatWasWritten() {
    const std::string dir = test::temporaryDirectory("atomic-bypath");
    writeFileAtomicallyByPath(dir + "/g.bin",
                              [](const std::string& temp) { test::writeText(temp, "abc"); });
    QCOMPARE(test::readBytes(dir + "/g.bin"), std::string("abc"));
    QVERIFY_EXCEPTION_THROWN(writeFileAtomicallyByPath(dir + "/h.bin", [](const std::string&) {}),
                             FileError);
    QCOMPARE(fileCount(dir), std::size_t(1));
  }
};

PVGRID_IO_SUITE(TestAtomicFile);
#include "TestAtomicFile.moc"
