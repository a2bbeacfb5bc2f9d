#pragma once

#include <cctype>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../common/ConfigFile.h"
#include "../common/MatrixChecks.h"
#include "CostFunctionQuadratic.h"
#include "activation/BarrierActivation.h"
#include "activation/LinearActivation.h"
#include "activation/PeriodicActivation.h"
#include "activation/RBFGaussActivation.h"
#include "activation/SingleActivation.h"
#include "term/TermLinear.h"
#include "term/TermMixed.h"
#include "term/TermQuadMult.h"
#include "term/TermQuadratic.h"
#include "term/TermSmoothAbs.h"

namespace ct {
namespace optcon {

/**
 * @brief Adds every `termN` block of an INFO (or .json) file to a cost function.
 *
 * A block has `name` (optional), `kind` (quadratic, linear, mixed, quadratic-multiplicative,
 * smooth-abs), `type` (0 intermediate, 1 final), `weights` and optionally `time_activation`
 * (`kind` single | periodic | rbf | barrier | linear with its parameters). Matrices and vectors
 * are sparse `(row,col) value` entries with an optional `scaling`:
 *   quadratic, quadratic-multiplicative: Q (n x n), R (m x m), x_des (n x 1), u_des (m x 1);
 *   linear: a (n x 1), b (m x 1), c (value); mixed: P (m x n);
 *   smooth-abs: a (n x 1), b (m x 1), x_des, u_des, alpha (value).
 * Unknown keys, missing required keys, wrong matrix entries and invalid weights (a Q that is not
 * PSD) throw a ct::Error naming the file, the block and the key.
 * Usage: `loadCostFunctionTerms("cost.info", cost);`
 */
template <int STATE_DIM, int CONTROL_DIM>
void loadCostFunctionTerms(const boost::property_tree::ptree& tree, const std::string& filename,
                           CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>& cost,
                           bool verbose = false);

template <int STATE_DIM, int CONTROL_DIM>
void loadCostFunctionTerms(const std::string& filename,
                           CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>& cost,
                           bool verbose = false) {
    loadCostFunctionTerms(readConfigFile(filename), filename, cost, verbose);
}

//! The same from a settings tree already read (parseConfigText); `filename` names it in errors.
template <int STATE_DIM, int CONTROL_DIM>
void loadCostFunctionTerms(const boost::property_tree::ptree& tree, const std::string& filename,
                           CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>& cost, bool verbose) {
    using boost::property_tree::ptree;
    using TermPtr = std::shared_ptr<TermBase<STATE_DIM, CONTROL_DIM>>;
    const int n = cost.stateDim(), m = cost.controlDim();
    int loaded = 0;
    // Terms are added only after every block parsed, so that a bad file changes nothing.
    std::vector<std::pair<TermPtr, bool>> parsed;
    for (const auto& top : tree) {
        const std::string block = top.first;
        const bool termName = block.size() > 4 && block.compare(0, 4, "term") == 0 &&
                              block.find_first_not_of("0123456789", 4) == std::string::npos;
        if (!termName) {
            // Other blocks may share the file (as in the original toolbox), but a term under a
            // misspelled name would be dropped without a word.
            std::string lowered = block.substr(0, 4);
            for (char& c : lowered)
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (lowered == "term" || top.second.get_child_optional("kind") ||
                top.second.get_child_optional("weights"))
                throw ct::Error("cost file '" + filename + "', block '" + block +
                                "': looks like a cost term but is not named term<N> (term0, "
                                "term1, ...)");
            continue;
        }
        const ptree& t = top.second;
        const std::string where = "cost file '" + filename + "', block '" + block + "'";
        auto fail = [&](const std::string& key, const std::string& what) {
            return ct::Error(where + ", key '" + key + "': " + what);
        };
        auto checkKeys = [&](const ptree& p, const std::set<std::string>& allowed,
                             const std::string& prefix) {
            for (const auto& e : p)
                if (!allowed.count(e.first))
                    throw fail(prefix + e.first, "unknown key");
        };
        checkKeys(t, {"name", "kind", "type", "weights", "time_activation"}, "");
        for (const char* required : {"kind", "type", "weights"})
            if (!t.get_child_optional(required))
                throw fail(required, "missing required key");
        const std::string kind = t.get<std::string>("kind");
        const std::string typeText = t.get<std::string>("type");
        if (typeText != "0" && typeText != "1")
            throw fail("type", "expected 0 (intermediate) or 1 (final), got '" + typeText + "'");
        const std::string name = t.get<std::string>("name", block);
        const ptree& w = t.get_child("weights");

        auto matrix = [&](const std::string& key, int rows, int cols, bool required) {
            const auto child = w.get_child_optional(key);
            if (!child) {
                if (required)
                    throw fail("weights." + key, "missing required key");
                return Eigen::MatrixXd::Zero(rows, cols).eval();
            }
            return readSparseMatrix(*child, rows, cols, where + ", key 'weights." + key + "'");
        };
        auto value = [&](const std::string& key, bool required, double fallback) {
            const auto child = w.get_child_optional(key);
            if (!child) {
                if (required)
                    throw fail("weights." + key, "missing required key");
                return fallback;
            }
            return parseNumber(child->data(), where + ", key 'weights." + key + "'");
        };

        TermPtr term;
        try {
            if (kind == "quadratic" || kind == "quadratic-multiplicative") {
                const QuadraticWeights q = readQuadraticWeights(w, n, m, where, kind);
                if (kind == "quadratic")
                    term = std::make_shared<TermQuadratic<STATE_DIM, CONTROL_DIM>>(
                        q.Q, q.R, q.x_des, q.u_des, name);
                else
                    term = std::make_shared<TermQuadMult<STATE_DIM, CONTROL_DIM>>(q.Q, q.R, q.x_des,
                                                                                  q.u_des, name);
            } else if (kind == "linear") {
                checkKeys(w, {"a", "b", "c"}, "weights.");
                term = std::make_shared<TermLinear<STATE_DIM, CONTROL_DIM>>(
                    matrix("a", n, 1, true), matrix("b", m, 1, true), value("c", false, 0.0), name);
            } else if (kind == "mixed") {
                checkKeys(w, {"P"}, "weights.");
                term = std::make_shared<TermMixed<STATE_DIM, CONTROL_DIM>>(matrix("P", m, n, true),
                                                                           name);
            } else if (kind == "smooth-abs") {
                checkKeys(w, {"a", "b", "x_des", "u_des", "alpha"}, "weights.");
                term = std::make_shared<TermSmoothAbs<STATE_DIM, CONTROL_DIM>>(
                    matrix("a", n, 1, true), matrix("b", m, 1, true), matrix("x_des", n, 1, false),
                    matrix("u_des", m, 1, false), value("alpha", true, 0.0), name);
            } else {
                throw fail("kind", "unknown kind '" + kind +
                                       "' (expected quadratic, linear, mixed, "
                                       "quadratic-multiplicative or smooth-abs)");
            }
        } catch (const ct::Error& e) {
            const std::string msg = e.what();
            if (msg.find(where) == 0)
                throw;
            throw fail("weights", msg);  // a weight the term rejected (e.g. Q not PSD)
        }

        if (const auto act = t.get_child_optional("time_activation")) {
            const std::string at = "time_activation.";
            auto num = [&](const std::string& key) {
                const auto c = act->get_child_optional(key);
                if (!c)
                    throw fail(at + key, "missing required key");
                return parseNumber(c->data(), where + ", key '" + at + key + "'");
            };
            const std::string akind = act->get<std::string>("kind", "");
            try {
                if (akind == "single") {
                    checkKeys(*act, {"kind", "t_on", "t_off"}, at);
                    term->setTimeActivation(
                        std::make_shared<SingleActivation>(num("t_on"), num("t_off")));
                } else if (akind == "periodic") {
                    checkKeys(*act,
                              {"kind", "active_percentage", "period", "activation_offset",
                               "period_offset"},
                              at);
                    term->setTimeActivation(std::make_shared<PeriodicActivation>(
                        num("active_percentage"), num("period"), num("activation_offset"),
                        num("period_offset")));
                } else if (akind == "rbf") {
                    checkKeys(*act, {"kind", "mu", "sigma"}, at);
                    term->setTimeActivation(
                        std::make_shared<RBFGaussActivation>(num("mu"), num("sigma")));
                } else if (akind == "barrier") {
                    checkKeys(*act, {"kind", "t_on", "t_off", "alpha"}, at);
                    term->setTimeActivation(std::make_shared<BarrierActivation>(
                        num("t_on"), num("t_off"), num("alpha")));
                } else if (akind == "linear") {
                    checkKeys(*act, {"kind", "t_on", "t_off", "slope", "offset"}, at);
                    term->setTimeActivation(std::make_shared<LinearActivation>(
                        num("t_on"), num("t_off"), num("slope"), num("offset")));
                } else {
                    throw fail(at + "kind", "unknown activation '" + akind +
                                                "' (expected single, periodic, rbf, barrier or "
                                                "linear)");
                }
            } catch (const ct::Error& e) {
                const std::string msg = e.what();
                if (msg.find(where) == 0)
                    throw;
                throw fail("time_activation", msg);
            }
        }
        parsed.emplace_back(term, typeText == "0");
        ++loaded;
        if (verbose)
            std::cout << "cost file '" << filename << "': loaded " << kind << " term '" << name
                      << "' (" << (typeText == "0" ? "intermediate" : "final") << ")\n";
    }
    if (loaded == 0)
        throw ct::Error("cost file '" + filename + "': no 'termN' blocks found");
    for (const auto& [term, intermediate] : parsed) {
        if (intermediate)
            cost.addIntermediateTerm(term);
        else
            cost.addFinalTerm(term);
    }
}

}  // namespace optcon
}  // namespace ct
