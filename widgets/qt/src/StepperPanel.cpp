#include "pvgrid/widgets/StepperPanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

#include "ValueBoxes.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

QToolButton* makeButton(QWidget* parent, QStyle::StandardPixmap icon, const QString& tip) {
  auto* button = new QToolButton(parent);
  button->setIcon(parent->style()->standardIcon(icon));
  button->setToolTip(tip);
  button->setAutoRaise(true);
  return button;
}

}  // namespace

StepperPanel::StepperPanel(WorkbenchSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  auto* first_button = makeButton(this, QStyle::SP_MediaSkipBackward, tr("First step (Home)"));
  auto* previous_button = makeButton(this, QStyle::SP_MediaSeekBackward, tr("Previous step (,)"));
  play_ = makeButton(this, QStyle::SP_MediaPlay, tr("Play / pause (Space)"));
  play_->setCheckable(true);
  auto* next_button = makeButton(this, QStyle::SP_MediaSeekForward, tr("Next step (.)"));
  auto* last_button = makeButton(this, QStyle::SP_MediaSkipForward, tr("Last step (End)"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setToolTip(tr("Scrub through the registration steps"));
  slider_->setMinimumWidth(120);  // a narrow window squeezes the other fields first
  label_ = new QLabel(this);
  label_->setMinimumWidth(110);
  speed_ = new QSpinBox(this);
  speed_->setRange(1, 30);
  speed_->setValue(2);
  speed_->setSuffix(tr(" steps/s"));
  speed_->setToolTip(tr("Playback speed"));
  guardValueBox(speed_);
  timer_ = new QTimer(this);

  for (QWidget* w : std::initializer_list<QWidget*>{first_button, previous_button, play_,
                                                    next_button, last_button}) {
    layout->addWidget(w);
  }
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);
  layout->addWidget(speed_);

  connect(first_button, &QToolButton::clicked, this, &StepperPanel::first);
  connect(previous_button, &QToolButton::clicked, this, &StepperPanel::previous);
  connect(next_button, &QToolButton::clicked, this, &StepperPanel::next);
  connect(last_button, &QToolButton::clicked, this, &StepperPanel::last);
  connect(play_, &QToolButton::toggled, this, &StepperPanel::setPlaying);
  connect(speed_, qOverload<int>(&QSpinBox::valueChanged), this, &StepperPanel::setSpeed);
  connect(slider_, &QSlider::valueChanged, &session_, &WorkbenchSession::setCurrentStep);
  connect(timer_, &QTimer::timeout, this, [this] {
    if (session_.currentStep() + 1 >= session_.stepCount()) {
      setPlaying(false);
    } else {
      next();
    }
  });
  connect(&session_, &WorkbenchSession::datasetChanged, this, &StepperPanel::refresh);
  connect(&session_, &WorkbenchSession::stepChanged, this, &StepperPanel::refresh);
  setSpeed(speed_->value());
  refresh();
}

void StepperPanel::first() {
  session_.setCurrentStep(0);
}
void StepperPanel::previous() {
  session_.setCurrentStep(session_.currentStep() - 1);
}
void StepperPanel::next() {
  session_.setCurrentStep(session_.currentStep() + 1);
}
void StepperPanel::last() {
  session_.setCurrentStep(session_.stepCount() - 1);
}

void StepperPanel::setPlaying(bool playing) {
  if (playing && session_.currentStep() + 1 >= session_.stepCount())
    first();
  playing ? timer_->start() : timer_->stop();
  const QSignalBlocker block(play_);
  play_->setChecked(playing);
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

bool StepperPanel::isPlaying() const {
  return timer_->isActive();
}

void StepperPanel::setSpeed(int steps_per_second) {
  timer_->setInterval(1000 / std::max(1, steps_per_second));
  if (speed_->value() != steps_per_second)
    speed_->setValue(steps_per_second);
}

void StepperPanel::refresh() {
  const int n = session_.stepCount();
  const QSignalBlocker block(slider_);
  slider_->setRange(0, std::max(0, n - 1));
  slider_->setValue(std::max(0, session_.currentStep()));
  slider_->setEnabled(n > 0);
  label_->setText(n > 0 ? tr("step %1 (0-%2)").arg(session_.currentStep()).arg(n - 1)
                        : tr("no steps"));
}

}  // namespace pvgrid::widgets
