#include "pvgrid/widgets/ThresholdPanel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "ValueBoxes.h"
#include "pvgrid/analysis/Histogram.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/widgets/HistogramRangeWidget.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {

ThresholdPanel::ThresholdPanel(WorkbenchSession& session, SideBySideView& views, QWidget* parent)
    : QWidget(parent), session_(session), views_(views) {
  auto* layout = new QVBoxLayout(this);
  histogram_ = new HistogramRangeWidget(this);
  layout->addWidget(histogram_);
  auto* values = new QHBoxLayout;
  min_ = new QDoubleSpinBox(this);
  max_ = new QDoubleSpinBox(this);
  for (QDoubleSpinBox* box : {min_, max_}) {
    box->setRange(0.0, 1.0);
    box->setDecimals(3);
    box->setSingleStep(0.01);
    guardValueBox(box);
  }
  min_->setPrefix(tr("p > "));
  max_->setPrefix(tr("p <= "));
  values->addWidget(min_);
  values->addWidget(max_);
  layout->addLayout(values);
  free_ = new QCheckBox(tr("free space (translucent)"), this);
  unknown_ = new QCheckBox(tr("unknown space (translucent)"), this);
  layout->addWidget(free_);
  layout->addWidget(unknown_);
  counts_ = new QLabel(this);
  counts_->setWordWrap(true);
  layout->addWidget(counts_);
  layout->addStretch(1);

  const ProbabilityRange& range = views_.threshold();
  histogram_->setRange(range.min, range.max);
  min_->setValue(range.min);
  max_->setValue(range.max);

  connect(histogram_, &HistogramRangeWidget::rangeChanged, this, &ThresholdPanel::setRange);
  connect(min_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { setRange(v, max_->value()); });
  connect(max_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { setRange(min_->value(), v); });
  connect(free_, &QCheckBox::toggled, this,
          [this] { setContextVisible(free_->isChecked(), unknown_->isChecked()); });
  connect(unknown_, &QCheckBox::toggled, this,
          [this] { setContextVisible(free_->isChecked(), unknown_->isChecked()); });
  connect(&session_, &WorkbenchSession::stepChanged, this, &ThresholdPanel::refreshHistogram);
  // Every redraw (a step, the threshold, the hidden ceiling) changes the count of shown cells.
  connect(&views_, &SideBySideView::shown, this, &ThresholdPanel::refreshCounts);
  refreshHistogram();
  refreshCounts();
}

void ThresholdPanel::setRange(double p_min, double p_max) {
  ProbabilityRange range;
  range.min = std::clamp(p_min, 0.0, 1.0);
  range.max = std::clamp(p_max, range.min, 1.0);
  range.min_exclusive = true;
  {
    const QSignalBlocker b1(min_);
    const QSignalBlocker b2(max_);
    min_->setValue(range.min);
    max_->setValue(range.max);
  }
  histogram_->setRange(range.min, range.max);
  views_.setThreshold(range);  // redraws, and shown() refreshes the counts
}

void ThresholdPanel::setContextVisible(bool free, bool unknown) {
  {
    const QSignalBlocker b1(free_);
    const QSignalBlocker b2(unknown_);
    free_->setChecked(free);
    unknown_->setChecked(unknown);
  }
  views_.setContextVisible(free, unknown);
}

void ThresholdPanel::refreshHistogram() {
  const auto map = session_.mapAfter(session_.currentStep());
  histogram_->setCounts(map ? probabilityHistogram(*map).counts : std::vector<std::size_t>{});
}

void ThresholdPanel::refreshCounts() {
  const auto map = session_.mapAfter(session_.currentStep());
  if (!map) {
    counts_->setText(tr("no map yet for this step"));
    return;
  }
  const CellCounts counts = map->counts();
  counts_->setText(tr("%1 cells shown\n%2 occupied, %3 free observed")
                       .arg(views_.shownCellCount())
                       .arg(counts.occupied)
                       .arg(counts.free));
}

}  // namespace pvgrid::widgets
