// crush: the parameters of the gauge metrics (see metrics.hpp), read from the deck's `analysis`.
#pragma once

namespace crush {

struct AnalysisParams {
  double time_zero = 0.0;
  double arrival_fraction = 0.5;
  double onset_fraction = 0.95;
  double plateau_delay = 0.3;
  double plateau_window = 1.0;
  double pre_arrival_margin = 0.5;  // the pre-arrival window ends this long before the arrival
};

}  // namespace crush
