// Cost functions from INFO and JSON files: the original toolbox's term blocks load with the
// values written in them, and every mistake names the file, the block and the key.
#include <gtest/gtest.h>

#include <ct/optcon/costfunction/CostFunctionAnalytical.h>
#include <unistd.h>
#include <fstream>

using namespace ct::optcon;

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
    char tmpl[] = "/tmp/ct-cost-file-XXXXXX";
    const std::string path = std::string(::mkdtemp(tmpl)) + "/" + name;
    std::ofstream(path) << text;
    return path;
}
std::string errorOf(const std::string& text) {
    try {
        CostFunctionAnalytical<2, 1> cost(writeFile("cost.info", text));
    } catch (const ct::Error& e) {
        return e.what();
    }
    return "";
}
const char* kFile = R"(
term0
{
    name "stage cost"
    kind "quadratic"
    type 0
    weights
    {
        Q
        {
            scaling 2.0
            (0,0) 1.0
            (1,1) 0.5
        }
        R
        {
            (0,0) 0.1
        }
        x_des
        {
            (0,0) 3.14
        }
    }
}
term1
{
    kind "quadratic"
    type 1
    weights
    {
        Q
        {
            (0,0) 100.0
            (1,1) 10.0
        }
        R
        {
        }
    }
}
term2
{
    name "late push"
    kind "linear"
    type 0
    weights
    {
        a
        {
            (1,0) 2.0
        }
        b
        {
            (0,0) -1.0
        }
        c 0.5
    }
    time_activation
    {
        kind single
        t_on 1.0
        t_off 2.0
    }
}
)";
}  // namespace

TEST(CostFunctionLoader, LoadsTermsWithTheirWeightsAndActivations) {
    CostFunctionAnalytical<2, 1> cost(writeFile("cost.info", kFile));
    ASSERT_EQ(cost.intermediateTerms().size(), 2u);
    ASSERT_EQ(cost.finalTerms().size(), 1u);
    EXPECT_EQ(cost.intermediateTerms()[0]->name(), "stage cost");
    EXPECT_EQ(cost.finalTerms()[0]->name(), "term1");
    const Eigen::Vector2d x(1.0, 2.0);
    const Eigen::Matrix<double, 1, 1> u = Eigen::Matrix<double, 1, 1>::Constant(3.0);
    // Stage cost: 2 * (1 (x0 - 3.14)^2 + 0.5 x1^2) + 0.1 u^2; the linear term is off at t = 0.5.
    cost.setCurrentStateAndControl(x, u, 0.5);
    const double quadratic = 2.0 * ((1.0 - 3.14) * (1.0 - 3.14) + 0.5 * 4.0) + 0.1 * 9.0;
    EXPECT_NEAR(cost.evaluateIntermediate(), quadratic, 1e-12);
    // ... and on at t = 1.5: + 2 x1 - u + 0.5.
    cost.setCurrentStateAndControl(x, u, 1.5);
    EXPECT_NEAR(cost.evaluateIntermediate(), quadratic + 4.0 - 3.0 + 0.5, 1e-12);
    EXPECT_NEAR(cost.evaluateTerminal(), 100.0 + 40.0, 1e-12);
}

TEST(CostFunctionLoader, LoadsJson) {
    const std::string json =
        R"json({"term0": {"kind": "mixed", "type": "0", "weights": {"P": {"(0,1)": "0.5"}}}})json";
    CostFunctionAnalytical<2, 1> cost(writeFile("cost.json", json));
    cost.setCurrentStateAndControl(Eigen::Vector2d(1.0, 4.0),
                                   Eigen::Matrix<double, 1, 1>::Constant(2.0));
    EXPECT_NEAR(cost.evaluateIntermediate(), 2.0 * 0.5 * 4.0, 1e-12);
}

namespace {
// Every other kind and every activation, with values checked against the formulas of the term
// and activation documentation, written out below.
const char* kAllKinds = R"(
term0
{
    kind quadratic-multiplicative
    type 0
    weights
    {
        Q
        {
            (0,0) 1.0
            (1,1) 0.5
        }
        R
        {
            (0,0) 0.1
        }
        x_des
        {
            (0,0) 0.5
        }
    }
    time_activation
    {
        kind periodic
        active_percentage 0.5
        period 0.4
        activation_offset 0.0
        period_offset 0.0
    }
}
term1
{
    kind smooth-abs
    type 0
    weights
    {
        a
        {
            (0,0) 2.0
        }
        b
        {
            (0,0) 1.0
        }
        alpha 0.1
    }
    time_activation
    {
        kind rbf
        mu 1.0
        sigma 0.5
    }
}
term2
{
    kind linear
    type 0
    weights
    {
        a
        {
            (1,0) 1.0
        }
        b
        {
        }
    }
    time_activation
    {
        kind barrier
        t_on 0.0
        t_off 1.0
        alpha 20.0
    }
}
term3
{
    kind linear
    type 0
    weights
    {
        a
        {
        }
        b
        {
        }
        c 1.0
    }
    time_activation
    {
        kind linear
        t_on 0.0
        t_off 2.0
        slope 0.5
        offset 0.25
    }
}
)";
}  // namespace

TEST(CostFunctionLoader, LoadsEveryKindAndEveryActivation) {
    CostFunctionAnalytical<2, 1> cost(writeFile("all.info", kAllKinds));
    ASSERT_EQ(cost.intermediateTerms().size(), 4u);
    const Eigen::Vector2d x(1.0, 2.0);
    const Eigen::Matrix<double, 1, 1> u = Eigen::Matrix<double, 1, 1>::Constant(3.0);
    const double quadMult = (0.5 * 0.5 * 1.0 + 2.0 * 2.0 * 0.5) * (0.1 * 9.0);
    const double smoothAbs = 2.0 * (std::sqrt(1.0 + 0.01) - 0.1) + (std::sqrt(9.0 + 0.01) - 0.1);
    auto logistic = [](double s) { return 1.0 / (1.0 + std::exp(-s)); };
    for (const double t : {0.1, 0.3, 0.9, 1.7}) {
        // periodic: on while fmod(t, 0.4) <= 0.2; rbf: exp(-(t - 1)^2 / (2 0.5^2));
        // barrier: logistic(20 t) logistic(20 (1 - t)); linear: 0.25 + 0.5 t on [0, 2].
        const double periodic = std::fmod(t, 0.4) <= 0.2 ? 1.0 : 0.0;
        const double rbf = std::exp(-(t - 1.0) * (t - 1.0) / (2 * 0.25));
        const double barrier = logistic(20 * t) * logistic(20 * (1 - t));
        const double ramp = 0.25 + 0.5 * t;
        cost.setCurrentStateAndControl(x, u, t);
        EXPECT_NEAR(cost.evaluateIntermediate(),
                    periodic * quadMult + rbf * smoothAbs + barrier * x(1) + ramp * 1.0, 1e-12)
            << "t = " << t;
    }
}

TEST(CostFunctionLoader, LoadsJsonWithSeveralKindsAndAnActivation) {
    const std::string json = R"json({
        "term0": {"kind": "quadratic", "type": "1",
                  "weights": {"Q": {"scaling": "2", "(0,0)": "1"}, "R": {}}},
        "term1": {"name": "lean", "kind": "smooth-abs", "type": "0",
                  "weights": {"a": {"(1,0)": "1"}, "b": {}, "alpha": "0.5"},
                  "time_activation": {"kind": "single", "t_on": "0", "t_off": "1"}},
        "term2": {"kind": "linear", "type": "0", "weights": {"a": {}, "b": {"(0,0)": "-2"}}}
    })json";
    CostFunctionAnalytical<2, 1> cost(writeFile("cost.json", json));
    ASSERT_EQ(cost.intermediateTerms().size(), 2u);
    ASSERT_EQ(cost.finalTerms().size(), 1u);
    EXPECT_EQ(cost.intermediateTerms()[0]->name(), "lean");
    const Eigen::Vector2d x(1.0, 2.0);
    const Eigen::Matrix<double, 1, 1> u = Eigen::Matrix<double, 1, 1>::Constant(3.0);
    cost.setCurrentStateAndControl(x, u, 0.5);
    EXPECT_NEAR(cost.evaluateIntermediate(), (std::sqrt(4.0 + 0.25) - 0.5) - 6.0, 1e-12);
    cost.setCurrentStateAndControl(x, u, 1.5);  // the smooth-abs term is off
    EXPECT_NEAR(cost.evaluateIntermediate(), -6.0, 1e-12);
    EXPECT_NEAR(cost.evaluateTerminal(), 2.0, 1e-12);
}

TEST(CostFunctionLoader, ErrorsNameTheFileTheBlockAndTheKey) {
    const std::string quad = "term0\n{\n kind quadratic\n type 0\n weights\n {\n";
    std::string e = errorOf(quad + "  Q\n  {\n   (0,0) -1.0\n  }\n  R\n  {\n  }\n }\n}\n");
    EXPECT_NE(e.find("cost.info"), std::string::npos) << e;
    EXPECT_NE(e.find("term0"), std::string::npos) << e;
    EXPECT_NE(e.find("semi-definite"), std::string::npos) << e;  // Q not PSD
    EXPECT_NE(e.find("'weights.Q'"), std::string::npos) << e;
    e = errorOf(quad + "  Q\n  {\n  }\n  R\n  {\n   (0,0) -0.1\n  }\n }\n}\n");
    EXPECT_NE(e.find("'weights.R'"), std::string::npos) << e;
    e = errorOf(quad + "  Q\n  {\n   (2,0) 1.0\n  }\n  R\n  {\n  }\n }\n}\n");
    EXPECT_NE(e.find("weights.Q"), std::string::npos) << e;
    EXPECT_NE(e.find("outside the 2 x 2"), std::string::npos) << e;
    e = errorOf(quad + "  Q\n  {\n   (0,0) 1.0\n  }\n }\n}\n");
    EXPECT_NE(e.find("'weights.R': missing required key"), std::string::npos) << e;
    e = errorOf(quad + "  Q\n  {\n  }\n  R\n  {\n  }\n  S\n  {\n  }\n }\n}\n");
    EXPECT_NE(e.find("'weights.S': unknown key"), std::string::npos) << e;
    e = errorOf("term0\n{\n kind quadratic\n weights\n {\n }\n}\n");
    EXPECT_NE(e.find("'type': missing required key"), std::string::npos) << e;
    e = errorOf("term0\n{\n kind cubic\n type 0\n weights\n {\n }\n}\n");
    EXPECT_NE(e.find("unknown kind 'cubic'"), std::string::npos) << e;
    e = errorOf("term0\n{\n kind linear\n type 2\n weights\n {\n }\n}\n");
    EXPECT_NE(e.find("'type'"), std::string::npos) << e;
    e = errorOf("term0\n{\n kind linear\n type 0\n colour red\n weights\n {\n }\n}\n");
    EXPECT_NE(e.find("'colour': unknown key"), std::string::npos) << e;
    e = errorOf(quad + "  Q\n  {\n   (0,0) lots\n  }\n  R\n  {\n  }\n }\n}\n");
    EXPECT_NE(e.find("'lots'"), std::string::npos) << e;
    e = errorOf("nothing 1\n");
    EXPECT_NE(e.find("no 'termN' blocks"), std::string::npos) << e;
    // A misspelled term block would have been skipped; other blocks may share the file.
    for (const char* misspelled : {"trem1", "term_1", "Term1", "term"}) {
        e = errorOf(
            "term0\n{\n kind linear\n type 0\n weights\n {\n  a\n  {\n  }\n  b\n  "
            "{\n  }\n }\n}\n" +
            std::string(misspelled) + "\n{\n kind linear\n type 0\n weights\n {\n }\n}\n");
        EXPECT_NE(e.find(std::string("block '") + misspelled +
                         "': looks like a cost term but is not named term<N>"),
                  std::string::npos)
            << e;
    }
    EXPECT_EQ(errorOf("solver\n{\n max_iterations 5\n}\nterm0\n{\n kind linear\n type 0\n "
                      "weights\n {\n  a\n  {\n  }\n  b\n  {\n  }\n }\n}\n"),
              "");
    e = errorOf("term0\n{\n kind linear\n");
    EXPECT_NE(e.find("malformed"), std::string::npos) << e;
    EXPECT_THROW((CostFunctionAnalytical<2, 1>("/nonexistent/cost.info")), ct::Error);
}

// The original's way: a default-constructed TermQuadratic reads one named block (its NLOC
// example's intermediateCost / finalCost), and addIntermediateTerm takes a verbose flag.
TEST(CostFunctionLoader, TermQuadraticLoadsANamedBlockAsInTheOriginal) {
    const std::string file = writeFile("nlocCost.info", R"(
intermediateCost
{
    name "running"
    weights
    {
        Q
        {
            (0,0) 2.0
            (1,1) 0.5
        }
        R
        {
            (0,0) 0.1
        }
        x_des
        {
            (0,0) 1.0
        }
    }
}
finalCost
{
    weights
    {
        Q
        {
            scaling 10
            (0,0) 1.0
            (1,1) 1.0
        }
        R
        {
            (0,0) 0.0
        }
    }
}
noControlWeight
{
    weights
    {
        Q
        {
            (0,0) 1.0
        }
    }
}
)");
    auto running = std::make_shared<TermQuadratic<2, 1>>();
    running->loadConfigFile(file, "intermediateCost", false);
    EXPECT_EQ(running->name(), "running");
    EXPECT_EQ(running->Q(), Eigen::Vector2d(2.0, 0.5).asDiagonal().toDenseMatrix());
    EXPECT_EQ(running->R()(0, 0), 0.1);
    // (x - x_des)'Q(x - x_des) + u'Ru at x = (0, 1), u = 0.3: 2 + 0.5 + 0.009.
    EXPECT_NEAR(running->evaluateLocal(Eigen::Vector2d(0.0, 1.0),
                                       Eigen::Matrix<double, 1, 1>::Constant(0.3), 0.0),
                2.509, 1e-12);
    TermQuadratic<2, 1> terminal;
    terminal.loadConfigFile(file, "finalCost");
    EXPECT_EQ(terminal.name(), "finalCost");
    EXPECT_EQ(terminal.Q(), (10.0 * Eigen::Matrix2d::Identity()).eval());

    auto errorOfBlock = [&](const std::string& block) {
        try {
            terminal.loadConfigFile(file, block);
        } catch (const ct::Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(errorOfBlock("noSuchCost").find("block 'noSuchCost': no such block"),
              std::string::npos);
    EXPECT_NE(errorOfBlock("noControlWeight").find("key 'weights.R': missing required key"),
              std::string::npos)
        << errorOfBlock("noControlWeight");
    EXPECT_EQ(terminal.Q(), (10.0 * Eigen::Matrix2d::Identity()).eval());  // unchanged

    CostFunctionAnalytical<2, 1> cost;
    testing::internal::CaptureStdout();
    EXPECT_EQ(cost.addIntermediateTerm(running, true), 0u);
    EXPECT_EQ(cost.addFinalTerm(std::make_shared<TermQuadratic<2, 1>>(terminal)), 0u);
    const std::string printed = testing::internal::GetCapturedStdout();
    EXPECT_NE(printed.find("added intermediate cost term 'running'"), std::string::npos);
    EXPECT_EQ(printed.find("final"), std::string::npos);  // not verbose
}
