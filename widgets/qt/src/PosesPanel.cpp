#include "pvgrid/widgets/PosesPanel.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QMimeData>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

#include "pvgrid/widgets/PoseTableModel.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

/// `field` as a CSV field: quoted when it holds a comma, a quote or a line break.
QString csvField(const QString& field) {
  if (!field.contains(',') && !field.contains('"') && !field.contains('\n'))
    return field;
  QString quoted = field;
  quoted.replace('"', "\"\"");
  return '"' + quoted + '"';
}

/// A cell for copying: full precision for numbers (the table rounds them for reading).
QString copyText(const PoseTableModel& model, int row, PoseColumn column) {
  const QVariant v = model.value(row, column);
  if (v.userType() == QMetaType::Double)
    return QString::number(v.toDouble(), 'g', 12);
  return model.text(row, column);
}

}  // namespace

PosesPanel::PosesPanel(WorkbenchSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  model_ = new PoseTableModel(session_, this);
  view_ = new QTableView(this);
  view_->setModel(model_);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setAlternatingRowColors(true);
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
  view_->verticalHeader()->setVisible(false);  // the stop column numbers the rows
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(view_);

  auto* copy = new QAction(tr("&Copy rows"), this);
  copy->setShortcut(QKeySequence::Copy);
  copy->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(copy, &QAction::triggered, this, &PosesPanel::copySelection);
  view_->addAction(copy);
  view_->setContextMenuPolicy(Qt::ActionsContextMenu);

  connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (current.isValid())
              session_.setCurrentStep(current.row());
          });
  connect(model_, &PoseTableModel::availabilityChanged, this, &PosesPanel::refreshColumns);
  // The current step's row stays in view, also when its row arrives after the step was set
  // (steps are shown while the registration is still running).
  const auto show_current = [this] {
    const int step = session_.currentStep();
    if (step >= 0 && step < model_->rowCount())
      view_->scrollTo(model_->index(step, 0));
  };
  connect(&session_, &WorkbenchSession::stepChanged, this, show_current);
  connect(model_, &QAbstractItemModel::rowsInserted, this, show_current);
  connect(model_, &QAbstractItemModel::modelReset, this, show_current);
  refreshColumns();
}

void PosesPanel::selectRows(int first, int last) {
  const int n = model_->rowCount();
  if (n == 0)
    return;
  first = std::clamp(first, 0, n - 1);
  last = std::clamp(last, first, n - 1);
  const QItemSelection rows(model_->index(first, 0),
                            model_->index(last, model_->columnCount() - 1));
  view_->selectionModel()->select(rows, QItemSelectionModel::ClearAndSelect);
  view_->selectionModel()->setCurrentIndex(model_->index(first, 0), QItemSelectionModel::NoUpdate);
  session_.setCurrentStep(first);
}

QString PosesPanel::selectionText(QChar separator) const {
  std::set<int> rows;
  for (const QModelIndex& index : view_->selectionModel()->selectedIndexes())
    rows.insert(index.row());
  QStringList lines;
  const auto field = [separator](const QString& s) { return separator == ',' ? csvField(s) : s; };
  QStringList header;
  for (int c = 0; c < model_->columnCount(); ++c) {
    if (!view_->isColumnHidden(c))
      header << field(PoseTableModel::title(static_cast<PoseColumn>(c)));
  }
  lines << header.join(separator);
  for (const int row : rows) {
    QStringList fields;
    for (int c = 0; c < model_->columnCount(); ++c) {
      if (!view_->isColumnHidden(c))
        fields << field(copyText(*model_, row, static_cast<PoseColumn>(c)));
    }
    lines << fields.join(separator);
  }
  return lines.join('\n') + '\n';
}

void PosesPanel::copySelection() const {
  auto* mime = new QMimeData;
  mime->setText(selectionText('\t'));
  mime->setData("text/csv", selectionText(',').toUtf8());
  QApplication::clipboard()->setMimeData(mime);
}

void PosesPanel::refreshColumns() {
  for (int c = 0; c < model_->columnCount(); ++c)
    view_->setColumnHidden(c, !model_->isColumnAvailable(static_cast<PoseColumn>(c)));
}

}  // namespace pvgrid::widgets
