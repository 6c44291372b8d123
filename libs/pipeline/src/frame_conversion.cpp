#include "frame_conversion.hpp"

#include "argus/astro/frames.hpp"

namespace argus::pipeline::detail {

io::StateRecord record_in_gcrf(const io::StateRecord& record) {
  if (record.frame == astro::Frame::GCRF) {
    return record;
  }
  io::StateRecord out = record;
  out.frame = astro::Frame::GCRF;
  out.state = astro::to_gcrf(record.state, record.frame);
  if (record.covariance) {
    // Frame transformations are affine in (r, v) at a fixed epoch, so the step size only has to
    // stay clear of round-off: 1 m and 1 mm/s.
    astro::Matrix6d jacobian;
    const astro::Vector6d x = record.state.as_vector();
    for (int k = 0; k < 6; ++k) {
      const double h = k < 3 ? 1.0 : 1e-3;
      astro::Vector6d plus = x;
      astro::Vector6d minus = x;
      plus(k) += h;
      minus(k) -= h;
      const auto fp = astro::to_gcrf(astro::CartesianState::from_vector(record.state.epoch, plus),
                                     record.frame);
      const auto fm = astro::to_gcrf(astro::CartesianState::from_vector(record.state.epoch, minus),
                                     record.frame);
      jacobian.col(k) = (fp.as_vector() - fm.as_vector()) / (2.0 * h);
    }
    out.covariance = jacobian * *record.covariance * jacobian.transpose();
  }
  return out;
}

}  // namespace argus::pipeline::detail
