#pragma once
// Thrown while exploring when a run leaves what the abstract model can
// represent; the engine reports the check as incomplete, never as holds.

#include <stdexcept>

namespace morphcheck::model {

class ModelLimitation : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace morphcheck::model
