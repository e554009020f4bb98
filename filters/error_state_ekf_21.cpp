// Explicit instantiation of the 21-state error-state EKF (with gyro and accel scale-factor states);
// the definitions are in error_state_ekf_impl.hpp.
#include "filters/error_state_ekf_impl.hpp"

namespace shipnav::filters {

template class ErrorStateEkf<kNumScaleStates>;
template UpdateResult ErrorStateEkf<kNumScaleStates>::update<1>(const MeasurementModel<1>&, double, AidStatus&, TimeNs);
template UpdateResult ErrorStateEkf<kNumScaleStates>::update<2>(const MeasurementModel<2>&, double, AidStatus&, TimeNs);
template UpdateResult ErrorStateEkf<kNumScaleStates>::update<3>(const MeasurementModel<3>&, double, AidStatus&, TimeNs);

}  // namespace shipnav::filters
