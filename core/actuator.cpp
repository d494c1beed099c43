#include "usvtrack/core/actuator.hpp"

namespace usv {

const ActuatorView& ActuatorView::ideal() {
  static const IdealActuator actuator;
  static const ActuatorView view(actuator, nullptr);
  return view;
}

}  // namespace usv
