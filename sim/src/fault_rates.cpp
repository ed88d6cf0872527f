#include "morphcheck/sim/fault_rates.hpp"

#include "morphcheck/sim/protocol_controller.hpp"

namespace morphcheck::sim {

FaultRates fault_rates(const model::FaultSet& faults) {
  FaultRates r;
  for (int k = 0; k < model::kMessageKinds; ++k) {
    const auto m = static_cast<model::Message>(k);
    if (model::is_bus_message(m) || m == model::Message::None) continue;
    // The checker's release exchange is one step: `ir-loss:release` loses
    // the acknowledgement too. `ir-loss` loses every IR kind, MSG-UnDocked
    // included, although the checker, which explores assembly only, never sends it.
    const bool release_ack = m == model::Message::ReleaseAck && faults.loses(model::Message::Release);
    if (faults.ir_loss_all || faults.loses(m) || release_ack) r.world.loss[kind_of(m)] = kIrLossRate;
  }
  if (faults.crosstalk) r.world.crosstalk = kCrosstalkRate;
  if (faults.dock_fail) r.world.lock_failure = kLockFailureRate;
  if (faults.stall) {
    r.world.stall_per_step = kStallRate;
    r.world.stall_steps = kStallSteps;
  }
  if (faults.death) r.world.death_per_step = kDeathRate;
  if (faults.bus_loss) r.bus_loss = kBusLossRate;
  r.any_world = faults.ir_loss_all || faults.crosstalk || faults.dock_fail || faults.stall || faults.death;
  for (int k = 0; k < model::kMessageKinds; ++k) r.any_world = r.any_world || faults.ir_loss[k];
  return r;
}

}  // namespace morphcheck::sim
