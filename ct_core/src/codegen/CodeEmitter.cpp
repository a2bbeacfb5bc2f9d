#include "ct/core/derivatives/codegen/CodeEmitter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ct/core/common/Error.h"

namespace ct {
namespace core {
namespace codegen {

void checkIdentifier(const std::string& name, const char* where) {
    bool ok =
        !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
    for (char ch : name)
        ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
    if (!ok)
        throw ct::Error(
            std::string(where) + ": '" + name +
            "' is not a C identifier (letters, digits and _, not starting with a digit)");
}

namespace {

std::string literal(double v) {
    if (std::isnan(v))
        return "NAN";
    if (std::isinf(v))
        return v > 0 ? "INFINITY" : "(-INFINITY)";
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    std::string s(buf);
    if (s.find_first_of(".eE") == std::string::npos)
        s += ".0";
    return v < 0 ? "(" + s + ")" : s;
}

}  // namespace

std::string emitFunction(const ExpressionGraph& g, const std::vector<int>& outputs,
                         const std::string& name, std::size_t chunkSize) {
    OutputLayout layout;
    layout.size = static_cast<int>(outputs.size());
    for (int k = 0; k < layout.size; ++k)
        layout.index.push_back(k);
    return emitFunction(g, outputs, name, chunkSize, layout);
}

std::string emitFunction(const ExpressionGraph& g, const std::vector<int>& outputs,
                         const std::string& name, std::size_t chunkSize,
                         const OutputLayout& layout) {
    checkIdentifier(name, "emitFunction");
    if (chunkSize == 0)
        throw ct::Error("emitFunction: chunkSize must be > 0");
    const std::size_t n = g.size();
    for (int out : outputs)
        if (out < 0 || static_cast<std::size_t>(out) >= n)
            throw ct::Error("emitFunction: an output is not a node of the graph");
    if (layout.index.size() != outputs.size())
        throw ct::Error("emitFunction: the output layout has " +
                        std::to_string(layout.index.size()) + " positions for " +
                        std::to_string(outputs.size()) + " outputs");
    std::vector<char> covered(static_cast<std::size_t>(std::max(layout.size, 0)), 0);
    for (int idx : layout.index) {
        if (idx < 0 || idx >= layout.size)
            throw ct::Error("emitFunction: output position " + std::to_string(idx) +
                            " outside [0, " + std::to_string(layout.size) + ")");
        if (covered[static_cast<std::size_t>(idx)])
            throw ct::Error("emitFunction: two outputs at position " + std::to_string(idx));
        covered[static_cast<std::size_t>(idx)] = 1;
    }

    // Live nodes: those the outputs reach.
    std::vector<char> live(n, 0);
    for (int out : outputs)
        live[static_cast<std::size_t>(out)] = 1;
    for (std::size_t i = n; i-- > 0;) {
        if (!live[i])
            continue;
        const Node& nd = g.node(static_cast<int>(i));
        for (int c : {nd.a, nd.b, nd.c})
            if (c >= 0)
                live[static_cast<std::size_t>(c)] = 1;
    }
    // Statements are the live operation nodes; assign each to a chunk.
    std::vector<int> chunkOf(n, -1);
    std::vector<int> statements;
    for (std::size_t i = 0; i < n; ++i) {
        const Op op = g.node(static_cast<int>(i)).op;
        if (live[i] && op != Op::Input && op != Op::Constant) {
            chunkOf[i] = static_cast<int>(statements.size() / chunkSize);
            statements.push_back(static_cast<int>(i));
        }
    }
    const int numChunks = static_cast<int>((statements.size() + chunkSize - 1) / chunkSize);
    // A value needs a work slot only if a later chunk reads it (outputs are stored where they are
    // computed). The slot is free again after the last chunk that reads it, which keeps the work
    // array, and so the cache lines it touches, small.
    std::vector<int> lastReader(n, -1);
    for (int s : statements) {
        const Node& nd = g.node(s);
        const int chunk = chunkOf[static_cast<std::size_t>(s)];
        for (int c : {nd.a, nd.b, nd.c})
            if (c >= 0 && chunkOf[static_cast<std::size_t>(c)] >= 0 &&
                chunkOf[static_cast<std::size_t>(c)] != chunk)
                lastReader[static_cast<std::size_t>(c)] = chunk;
    }
    std::vector<int> slot(n, -1);
    int numSlots = 0;
    {
        std::vector<std::vector<int>> releasedAfter(static_cast<std::size_t>(numChunks));
        std::vector<int> freeSlots;
        int chunk = -1;
        for (int s : statements) {
            const int c = chunkOf[static_cast<std::size_t>(s)];
            for (; chunk < c; ++chunk)
                if (chunk >= 0)
                    for (int sl : releasedAfter[static_cast<std::size_t>(chunk)])
                        freeSlots.push_back(sl);
            const int last = lastReader[static_cast<std::size_t>(s)];
            if (last < 0)
                continue;
            int sl;
            if (freeSlots.empty()) {
                sl = numSlots++;
            } else {
                sl = freeSlots.back();
                freeSlots.pop_back();
            }
            slot[static_cast<std::size_t>(s)] = sl;
            releasedAfter[static_cast<std::size_t>(last)].push_back(sl);
        }
    }
    // Output positions of each computed node, stored right after its statement.
    std::vector<std::vector<int>> storeAt(n);
    for (std::size_t k = 0; k < outputs.size(); ++k)
        if (chunkOf[static_cast<std::size_t>(outputs[k])] >= 0)
            storeAt[static_cast<std::size_t>(outputs[k])].push_back(layout.index[k]);

    auto ref = [&](int node, int chunk) -> std::string {
        const Node& nd = g.node(node);
        if (nd.op == Op::Input)
            return "in[" + std::to_string(static_cast<int>(nd.value)) + "]";
        if (nd.op == Op::Constant)
            return literal(nd.value);
        if (chunkOf[static_cast<std::size_t>(node)] == chunk &&
            slot[static_cast<std::size_t>(node)] < 0)
            return "v" + std::to_string(node);
        return "w[" + std::to_string(slot[static_cast<std::size_t>(node)]) + "]";
    };

    std::ostringstream os;
    for (int chunk = 0; chunk < numChunks; ++chunk) {
        os << "static void " << name << "_part" << chunk
           << "(const double* restrict in, double* restrict out, double* restrict w) {\n";
        os << "  (void)in; (void)out; (void)w;\n";
        const std::size_t begin = static_cast<std::size_t>(chunk) * chunkSize;
        const std::size_t end = std::min(statements.size(), begin + chunkSize);
        for (std::size_t k = begin; k < end; ++k) {
            const int s = statements[k];
            const Node& nd = g.node(s);
            const std::string a = nd.a >= 0 ? ref(nd.a, chunk) : "";
            const std::string b = nd.b >= 0 ? ref(nd.b, chunk) : "";
            const std::string c = nd.c >= 0 ? ref(nd.c, chunk) : "";
            std::string e;
            switch (nd.op) {
                case Op::Add:
                    e = a + " + " + b;
                    break;
                case Op::Sub:
                    e = a + " - " + b;
                    break;
                case Op::Mul:
                    e = a + " * " + b;
                    break;
                case Op::Div:
                    e = a + " / " + b;
                    break;
                case Op::Neg:
                    e = "-" + a;
                    break;
                case Op::Greater:
                case Op::GreaterEqual:
                case Op::Less:
                case Op::LessEqual:
                    e = "(" + a + " " + opName(nd.op) + " " + b + ") ? 1.0 : 0.0";
                    break;
                case Op::Select:
                    e = "(" + a + " != 0.0) ? " + b + " : " + c;
                    break;
                case Op::Pow:
                case Op::Atan2:
                case Op::Min:
                case Op::Max:
                    e = std::string(opName(nd.op)) + "(" + a + ", " + b + ")";
                    break;
                default:
                    e = std::string(opName(nd.op)) + "(" + a + ")";
                    break;
            }
            if (slot[static_cast<std::size_t>(s)] >= 0)
                os << "  w[" << slot[static_cast<std::size_t>(s)] << "] = " << e << ";\n";
            else
                os << "  const double v" << s << " = " << e << ";\n";
            for (int idx : storeAt[static_cast<std::size_t>(s)])
                os << "  out[" << idx << "] = " << ref(s, chunk) << ";\n";
        }
        os << "}\n\n";
    }
    os << "int " << name << "_work_size(void) { return " << numSlots << "; }\n\n";
    os << "void " << name
       << "(const double* restrict in, double* restrict out, double* restrict w) {\n";
    os << "  (void)in; (void)out; (void)w;\n";
    // With gaps in the layout, clear all of out first and let the stores overwrite it: one
    // memset measured faster than zeroing only the gaps, by runs (small memsets become
    // `rep stos`) or by single stores.
    if (std::find(covered.begin(), covered.end(), 0) != covered.end())
        os << "  memset(out, 0, " << layout.size << " * sizeof(double));\n";
    for (std::size_t k = 0; k < outputs.size(); ++k)
        if (chunkOf[static_cast<std::size_t>(outputs[k])] < 0)
            os << "  out[" << layout.index[k] << "] = " << ref(outputs[k], -1) << ";\n";
    for (int chunk = 0; chunk < numChunks; ++chunk)
        os << "  " << name << "_part" << chunk << "(in, out, w);\n";
    os << "}\n";
    return os.str();
}

}  // namespace codegen
}  // namespace core
}  // namespace ct
