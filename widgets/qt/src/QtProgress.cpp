#include "pvgrid/widgets/QtProgress.h"

#include <algorithm>

namespace pvgrid::widgets {

void QtProgress::update(double fraction, std::string_view) {
  fraction_.store(std::clamp(fraction, 0.0, 1.0));
}

}  // namespace pvgrid::widgets
