#pragma once

#include <atomic>

#include "EventHandler.h"

namespace ct {
namespace core {

/**
 * @brief Stops an integration from another thread: kill() makes the next step the last one.
 *
 * Usage: `auto kill = std::make_shared<KillIntegrationEventHandler<2>>();
 * integ.addEventHandler(kill);
 * ... kill->kill();`
 */
template <int STATE_DIM, typename SCALAR = double>
class KillIntegrationEventHandler : public EventHandler<STATE_DIM, SCALAR> {
public:
    using typename EventHandler<STATE_DIM, SCALAR>::StateVectorT;

    bool checkEvent(const StateVectorT&, const SCALAR&) override { return killed_.load(); }
    void handleEvent(const StateVectorT&, const SCALAR&) override {}
    //! kill() persists across integrations until resetKill(); reset() leaves it alone on purpose.
    void kill() { killed_.store(true); }
    void resetKill() { killed_.store(false); }
    bool isKilled() const { return killed_.load(); }

private:
    std::atomic<bool> killed_{false};
};

}  // namespace core
}  // namespace ct
