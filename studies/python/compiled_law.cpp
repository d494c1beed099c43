#include "compiled_law.hpp"

namespace usv::python {

namespace {

void put(double* at, const Vec3& v) {
  for (int i = 0; i < 3; ++i) at[i] = v[i];
}
void put(double* at, const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) at[3 * r + c] = m(r, c);
}

}  // namespace

void pack_compiled_input(const ControlInput& in, const VesselModel& nominal, double* input) {
  namespace at = compiled_input;
  input[at::t] = in.t;
  put(input + at::eta, in.eta);
  put(input + at::nu, in.nu);
  put(input + at::eta_dot, in.eta_dot);
  put(input + at::eta_d, in.ref.position);
  put(input + at::eta_d_dot, in.ref.velocity);
  put(input + at::eta_d_ddot, in.ref.acceleration);
  RigidBodyTerms n;
  nominal.evaluate(in.t, in.nu, n);
  put(input + at::inertia, n.inertia);
  put(input + at::coriolis, n.coriolis);
  put(input + at::damping, n.damping);
  put(input + at::limits, actuator_of(in).limits());
}

}  // namespace usv::python
