// A plugin whose parameters are a struct, built twice from this one source (tests/plugins/CMakeLists.txt):
// as "typed-law", and, with USVTRACK_TEST_EXTRA_FIELD defined, as "typed-law-plus", whose struct has one
// field more. tests/cli/plugin_struct_test.cpp and tests/python/test_parameters.py check that the field is
// in `usvtrack keys`, in summary.json and in the Python module, and acts on the law, with nothing else
// changed: the field's member and its serialize line are all there is to it (and, here, the law's use
// of it, which is why one adds a parameter).
//
// The law is a PD law with model feedforward (examples/plugin/pd_controller.cpp), its force limited
// per axis when force_limit is set.
#include <algorithm>
#include <memory>
#include <optional>

#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace {

enum class Feedforward { model, none };

struct TypedLawParameters {
  usv::Vec3 kp, kd;
  Feedforward feedforward = Feedforward::model;
  std::optional<double> force_limit;
#ifdef USVTRACK_TEST_EXTRA_FIELD
  int active_axes = 3;
#endif

  template <class Archive>
  void serialize(Archive& a) {
    a.vec3("kp", kp, "25, 25, 25", "proportional gains per axis x, y, psi", "1/s^2").above(0.0);
    a.vec3("kd", kd, "10, 10, 10", "derivative gains per axis x, y, psi", "1/s").above(0.0);
    a.choice("feedforward", feedforward, "model", {{"model", Feedforward::model}, {"none", Feedforward::none}},
             "model: the nominal model's C nu + D nu and the reference's acceleration; none: the PD terms alone");
    a.optional_real("force_limit", force_limit, "largest |tau_i| the law commands; empty: no limit", "N").above(0.0);
#ifdef USVTRACK_TEST_EXTRA_FIELD
    a.integer("active_axes", active_axes, "3", "the axes the law acts on, from x: 1 (x), 2 (x, y) or 3").at_least(1).at_most(3);
#endif
  }
};

class TypedLaw final : public usv::Controller {
 public:
  TypedLaw(const usv::ControllerSetup& setup, const TypedLawParameters& p) : nominal_(setup.nominal), p_(p) {}

  void compute(const usv::ControlInput& in, usv::ControlOutput& out) const override {
    const usv::Vec3 eta_e = in.eta - in.ref.position;
    const usv::Vec3 omega_e = in.eta_dot - in.ref.velocity;
    const bool model = p_.feedforward == Feedforward::model;
    const usv::Vec3 accel = (model ? in.ref.acceleration : usv::Vec3::Zero()) - p_.kp.cwiseProduct(eta_e) -
                            p_.kd.cwiseProduct(omega_e);
    usv::RigidBodyTerms n;
    nominal_.evaluate(in.t, in.nu, n);
    out.tau = n.inertia * (usv::rotation(in.eta[2]).transpose() * accel - usv::skew_yaw(in.nu[2]) * in.nu);
    if (model) out.tau += n.coriolis * in.nu + n.damping * in.nu;
    if (p_.force_limit)
      for (int i = 0; i < 3; ++i) out.tau[i] = std::clamp(out.tau[i], -*p_.force_limit, *p_.force_limit);
#ifdef USVTRACK_TEST_EXTRA_FIELD
    for (int i = p_.active_axes; i < 3; ++i) out.tau[i] = 0.0;
#endif
    out.sliding.setZero();
  }

  usv::ParameterReport parameters() const override { return usv::parameter_report(p_); }

 private:
  const usv::VesselModel& nominal_;
  TypedLawParameters p_;
};

usv::ControllerFactory typed_law_factory() {
  return usv::controller_factory<TypedLawParameters>(
      USVTRACK_TEST_LAW_NAME, "a PD law whose parameters are a struct (test plugin)",
      [](const usv::ControllerSetup& setup, const TypedLawParameters& p) { return std::make_unique<TypedLaw>(setup, p); });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(typed_law_factory)
