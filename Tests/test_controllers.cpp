// Trained controllers: the weights file round-trips and rejects bad files at load time; the
// shipped GRU holds Helmholtz from the in-band start on A; inference allocates nothing.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "AllocationCounter.h"
#include "FileText.h"
#include "control/Episode.h"
#include "learning/ModelFile.h"
#include "learning/NeuralController.h"

using namespace arco;

namespace {

ModelScaling someScaling()
{
    Eigen::RowVectorXd inputMean(kModelInputs), inputStd(kModelInputs), outputMean(kModelOutputs), outputStd(kModelOutputs);
    for (int k = 0; k < kModelInputs; ++k) {
        inputMean[k] = 0.1 * k;
        inputStd[k] = 1.0 + k;
    }
    outputMean << 0.001, -0.002;
    outputStd << 0.03, 0.007;
    return {Normalizer(inputMean, inputStd), Normalizer(outputMean, outputStd)};
}

std::filesystem::path shipped(const char* name)
{
    return std::filesystem::path(ARCO_TEST_RESOURCES) / "controllers" / name;
}

} // namespace

TEST_CASE("weights files round-trip for every architecture", "[controllers]")
{
    std::mt19937_64 rng(5);
    for (Architecture a : kArchitectures) {
        std::unique_ptr<SequenceModel> model = makeModel(a);
        model->initialise(rng);
        ModelProvenance p;
        p.string = 'D';
        p.seed = 17;
        p.epochs = 12;
        const std::string text = formatModel(*model, someScaling(), p);
        LoadedModel back = parseModel(text, "round-trip");
        INFO(architectureId(a));
        REQUIRE(back.model->architecture() == a);
        CHECK(back.model->parameters() == model->parameters());
        CHECK(back.scaling.inputs.stdDev() == someScaling().inputs.stdDev());
        CHECK(back.scaling.outputs.mean() == someScaling().outputs.mean());
        CHECK(back.provenance.seed == 17);
        CHECK(back.provenance.string == 'D');
        CHECK(formatModel(*back.model, back.scaling, back.provenance) == text);
    }
}

TEST_CASE("bad weights files are rejected at load time with the field named", "[controllers]")
{
    std::mt19937_64 rng(6);
    std::unique_ptr<SequenceModel> model = makeModel(Architecture::Gru);
    model->initialise(rng);
    const std::string good = formatModel(*model, someScaling(), {});
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = good;
        const std::size_t at = t.find(from);
        REQUIRE(at != std::string::npos);
        return t.replace(at, from.size(), to);
    };
    CHECK_THROWS_WITH(parseModel(good.substr(0, good.size() / 2), "half.json"), Catch::Contains("half.json") && Catch::Contains("JSON"));
    CHECK_THROWS_WITH(parseModel(replaced("\"version\": " + std::to_string(kModelFileVersion), "\"version\": 7"), "v"),
                      Catch::Contains("version 7"));
    CHECK_THROWS_WITH(parseModel(replaced("\"gru\"", "\"lstm\""), "a"), Catch::Contains("architecture"));
    CHECK_THROWS_WITH(parseModel(replaced("\"parameter_count\": 1362", "\"parameter_count\": 1361"), "c"),
                      Catch::Contains("parameter_count"));
    CHECK_THROWS_WITH(parseModel(replaced("\"input_std\": [", "\"input_std\": [0.0, "), "s"), Catch::Contains("input_std"));
    CHECK_THROWS_WITH(parseModel(replaced("\"arco-controller\"", "\"something-else\""), "f"), Catch::Contains("format"));
    // A GRU file claiming to be a feedforward model: parameter count and blocks disagree.
    CHECK_THROWS(parseModel(replaced("\"gru\"", "\"mlp\""), "m"));
    CHECK_THROWS_WITH(loadModel("/no/such/model.json"), Catch::Contains("/no/such/model.json"));
}

TEST_CASE("inference allocates nothing and a reset restores the first answer", "[controllers][realtime]")
{
    std::mt19937_64 rng(8);
    for (Architecture a : kArchitectures) {
        std::unique_ptr<SequenceModel> model = makeModel(a);
        model->initialise(rng);
        NeuralController controller(std::move(model), someScaling());
        ControlSettings settings;
        const ControlContext context{0.2, 1.6, 0.3, &settings, commandBoxFor(openString("A"))};
        const ControlFeatures z{0.2, 1.0, 0.89, -7.0, 0.05, 1.6, 0.3};
        controller.reset();
        const ControlIncrement first = controller.decide(z, context);
        ControlIncrement later{};
        std::size_t allocations = 0;
        {
            arco::testing::AllocationCounter counter;
            for (int i = 0; i < 100; ++i)
                later = controller.decide(z, context);
            allocations = counter.count();
        }
        INFO(architectureId(a));
        CHECK(allocations == 0);
        CHECK(std::isfinite(later.frogForce));
        controller.reset();
        const ControlIncrement again = controller.decide(z, context);
        CHECK(again.frogForce == first.frogForce);
        CHECK(again.bowSpeed == first.bowSpeed);
    }
}

TEST_CASE("the shipped GRU holds Helmholtz from the in-band start on A and completes the stroke", "[controllers]")
{
    const std::filesystem::path path = shipped("A-gru.json");
    REQUIRE(std::filesystem::exists(path));
    LoadedModel loaded = loadModel(path);
    REQUIRE(loaded.model->architecture() == Architecture::Gru);
    NeuralController controller(std::move(loaded.model), loaded.scaling);
    const EpisodeRecord e = runEpisode(BowedStringSetup{}, controller, EpisodeStart::Band);
    INFO(e.summary.steps << " steps, " << e.summary.helmholtzPercent << "% Helmholtz");
    CHECK(e.summary.helmholtzPercent >= 85.0);
    CHECK(e.summary.completed);
}

TEST_CASE("every shipped controller loads, matches its file name and is exactly what arco writes", "[controllers]")
{
    for (const char* s : {"G", "D", "A", "E"})
        for (const char* arch : {"gru", "mlp"}) {
            const std::filesystem::path path = shipped((std::string(s) + "-" + arch + ".json").c_str());
            INFO(path.string());
            REQUIRE(std::filesystem::exists(path));
            const LoadedModel m = loadModel(path);
            CHECK(architectureId(m.model->architecture()) == arch);
            CHECK(m.provenance.string == s[0]);
            CHECK(formatModel(*m.model, m.scaling, m.provenance) == arco::testing::readFile(path));  // what arco writes
        }
}

#include "learning/models/Mlp.h"

TEST_CASE("an MLP without hidden layers is the affine map of Table 'capacity'", "[controllers][models]")
{
    models::Mlp linear(std::vector<int>{});
    REQUIRE(linear.parameterCount() == kModelOutputs * kModelInputs + kModelOutputs);
    std::mt19937_64 rng(2);
    linear.initialise(rng);
    for (Eigen::Index k = 0; k < linear.parameters().size(); ++k)
        linear.parameters()[k] = 0.01 * static_cast<double>(k) - 0.05;
    Eigen::MatrixXd x = Eigen::MatrixXd::Random(5, kModelInputs);
    const Eigen::MatrixXd y = linear.forward(x);
    const std::vector<ParameterBlock> blocks = linear.blocks();
    REQUIRE(blocks.size() == 2);
    const Eigen::Map<const Eigen::MatrixXd> w(linear.parameters().data() + blocks[0].offset, kModelOutputs, kModelInputs);
    const Eigen::Map<const Eigen::VectorXd> b(linear.parameters().data() + blocks[1].offset, kModelOutputs);
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
        const Eigen::VectorXd expected = w * x.row(r).transpose() + b;
        CHECK((y.row(r).transpose() - expected).cwiseAbs().maxCoeff() < 1e-14);
    }
    CHECK_THROWS(models::Mlp(std::vector<int>{32, 0}));
}
