#pragma once
// The whole state of a time stepper (velocity, AB2 history, pressure): what the implicit coupling
// saves to try a step and go back, and what a checkpoint stores.
#include "fluid/field.hpp"

namespace capsflow::fluid {

struct StepperState {
  MacField u, nprev;
  Field p;
  bool have_prev = false;
};

}  // namespace capsflow::fluid
