// libFuzzer target: cost functions from settings text (INFO, or JSON when the first byte is odd)
// for a 3-state, 2-input problem; refusals are ct::Errors, anything else is a finding.
#include <ct/optcon/costfunction/CostFunctionAnalytical.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    const bool json = (data[0] & 1) != 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        const auto tree = ct::optcon::parseConfigText(text, json, "<fuzz input>");
        ct::optcon::CostFunctionAnalytical<Eigen::Dynamic, Eigen::Dynamic> cost(3, 2);
        ct::optcon::loadCostFunctionTerms(tree, "<fuzz input>", cost);
        const Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 0.5), u = Eigen::VectorXd::Ones(2);
        cost.setCurrentStateAndControl(x, u, 0.3);
        (void)cost.evaluateIntermediate();
        (void)cost.evaluateTerminal();
    } catch (const ct::Error&) {
    }
    return 0;
}
