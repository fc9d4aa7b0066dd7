// The controller reader against a corpus made from shipped controllers: truncations, bit flips,
// every field set to NaN, +-inf, 1e400, 1e308, a negative value, an integer that would truncate,
// the wrong type and the wrong shape, extreme normalisation, and foreign files. Every variant is
// rejected naming the file and the field or line, or loads to exactly the original controller.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "Corpus.h"
#include "FileText.h"
#include "learning/ModelFile.h"
#include "util/Fnv1a64.h"

using namespace arco;
using arco::testing::Variant;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string shippedController(const std::string& name)
{
    const std::string text = arco::testing::readFile(fs::path(ARCO_TEST_RESOURCES) / "controllers" / name);
    REQUIRE_FALSE(text.empty());
    return text;
}

// A deliberately rewritten file: the checksum recomputed by the documented rule (the document
// without its checksum, as nlohmann prints it compactly), so the variant reaches the field checks.
std::string sealed(json document)
{
    json body = document;
    body.erase("checksum");
    document["checksum"] = fnv1a64Tag(body.dump());
    return document.dump(1) + "\n";
}

// "/blocks/0/values/17" as the reader names it: "blocks[0].values[17]".
std::string fieldName(const json::json_pointer& pointer)
{
    std::string name;
    const std::string rest = pointer.to_string();
    for (std::size_t start = 1; start <= rest.size();) {
        const std::size_t end = std::min(rest.find('/', start), rest.size());
        const std::string token = rest.substr(start, end - start);
        const bool index = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
        name += index ? "[" + token + "]" : (name.empty() ? "" : ".") + token;
        start = end + 1;
    }
    return name;
}

// The leaves a mutation visits: every scalar field and array element, but only the first, middle
// and last value of the first and last parameter block (a block holds hundreds of like values).
std::vector<json::json_pointer> leavesOf(const json& document)
{
    std::vector<json::json_pointer> leaves;
    const std::size_t lastBlock = document["blocks"].size() - 1;
    const json flat = document.flatten();
    for (const auto& [path, unused] : flat.items()) {
        const json::json_pointer pointer(path);
        if (path.rfind("/blocks/", 0) == 0) {
            const std::size_t block = std::stoul(path.substr(8));
            if (block != 0 && block != lastBlock)
                continue;
            if (path.find("/values/") != std::string::npos) {
                const std::size_t value = std::stoul(path.substr(path.rfind('/') + 1));
                const std::size_t count = document["blocks"][block]["values"].size();
                if (value != 0 && value != count / 2 && value != count - 1)
                    continue;
            }
        }
        leaves.push_back(pointer);
    }
    return leaves;
}

// What each leaf is set to. Every one is invalid wherever it lands: values that are valid for some
// field (a negative weight, a tiny mean) are given only to fields where they are not.
std::vector<json> badValuesFor(const json::json_pointer& pointer, const json& value)
{
    const std::string path = pointer.to_string();
    std::vector<json> bad = {json(1e308), json(-1e308), json::object(), json::array(), json(nullptr), json(true)};
    if (value.is_string()) {
        bad.push_back(json(1));
        bad.push_back(json(std::string(2000, 'y')));
        if (path != "/training/dataset") {  // free text: any short string is a valid one
            bad.push_back(json("zz"));
            bad.push_back(json(""));
            bad.push_back(json(value.get<std::string>() + std::string(1, '\0')));
        }
        return bad;
    }
    bad.push_back(json("1"));
    if (value.is_number_unsigned()) {
        const std::uint64_t v = value.get<std::uint64_t>();
        bad.push_back(json(-1));
        bad.push_back(json(static_cast<double>(v) + 0.5));
        if (path != "/training/seed")  // any 64-bit seed is a valid one
            bad.push_back(json(v + (std::uint64_t{1} << 32)));  // truncated to 32 bits it would read as v
        bad.push_back(json(18446744073709551616.0));          // one past the largest 64-bit integer
        return bad;
    }
    const bool nonNegative = path.find("_std/") != std::string::npos || path.find("loss") != std::string::npos ||
                             path == "/training/seconds";
    if (nonNegative) {
        bad.push_back(json(-value.get<double>()));
        bad.push_back(json(-1.0));
    }
    if (path.find("_std/") != std::string::npos)
        for (const double tiny : {0.0, 1e-308, 5e-324, 1e-7})
            bad.push_back(json(tiny));
    return bad;
}

// Tokens JSON has no value for, written into the text where a number stands.
const std::vector<std::string> kRawTokens = {"NaN", "Infinity", "-Infinity", "1e400", "-1e400", "0x10", "1.e5", "+1"};

void addFieldMutations(std::vector<Variant>& out, const json& document)
{
    for (const json::json_pointer& leaf : leavesOf(document)) {
        const std::string name = "field '" + fieldName(leaf) + "'";
        const bool isChecksum = leaf.to_string() == "/checksum";
        for (const json& bad : badValuesFor(leaf, document.at(leaf))) {
            json mutated = document;
            mutated[leaf] = bad;
            out.push_back({name + " = " + bad.dump().substr(0, 40),
                           isChecksum ? mutated.dump(1) + "\n" : sealed(mutated), name});
        }
        if (document.at(leaf).is_number())
            for (const std::string& token : kRawTokens) {
                json mutated = document;
                mutated[leaf] = "@@token@@";
                std::string text = mutated.dump(1) + "\n";
                text.replace(text.find("\"@@token@@\""), 11, token);
                out.push_back({name + " = " + token, text, "at line "});
            }
    }
}

// Arrays one element short or long, objects with a key missing or one too many.
void addShapeMutations(std::vector<Variant>& out, const json& document)
{
    const std::vector<std::string> containers = {"", "/inputs", "/outputs", "/normalisation", "/normalisation/input_std",
                                                 "/normalisation/output_mean", "/blocks", "/blocks/0", "/blocks/0/values",
                                                 "/training"};
    for (const std::string& path : containers) {
        const json::json_pointer pointer(path);
        const json& container = document.at(pointer);
        if (container.is_array()) {
            json shorter = document, longer = document;
            shorter.at(pointer).erase(shorter.at(pointer).size() - 1);
            longer.at(pointer).push_back(container.back());
            out.push_back({path + " one element short", sealed(shorter), ""});
            out.push_back({path + " one element long", sealed(longer), ""});
            continue;
        }
        for (const auto& [key, unused] : container.items()) {
            json missing = document;
            missing.at(pointer).erase(key);
            out.push_back({path + "/" + key + " removed", key == "checksum" ? missing.dump(1) : sealed(missing), ""});
        }
        json extra = document;
        extra.at(pointer)["zz_unknown"] = 1;
        out.push_back({path + " with an unknown key", sealed(extra), "zz_unknown"});
    }
}

} // namespace

TEST_CASE("a corpus of damaged controller files: each is rejected naming its field or line, or loads the same",
          "[controllers][corpus]")
{
    int variants = 0, rejected = 0, identical = 0;
    // The GRU in full; the MLP (other blocks, other names) through the field checks only.
    for (const std::string name : {"A-gru.json", "G-mlp.json"}) {
        const std::string text = shippedController(name);
        const json document = json::parse(text);
        std::vector<Variant> corpus;
        if (name == "A-gru.json") {
            arco::testing::addTruncations(corpus, text, 40, 60);
            arco::testing::addByteFlips(corpus, text, 400, 21);
            arco::testing::addForeignFiles(corpus, text, 22);
            arco::testing::addJsonHazards(corpus, text, 30);
        }
        addFieldMutations(corpus, document);
        addShapeMutations(corpus, document);

        const auto load = [&](const std::string& variant) {
            const LoadedModel m = parseModel(variant, name);
            return formatModel(*m.model, m.scaling, m.provenance);
        };
        const auto where = [](const std::string& message) {
            return message.find("field '") != std::string::npos || message.find("at line ") != std::string::npos;
        };
        const arco::testing::Tally t = arco::testing::runCorpus(corpus, "controller file '" + name + "'", text, load, where);
        variants += t.variants;
        rejected += t.rejected;
        identical += t.identical;
    }
    WARN("controller corpus: " << variants << " variants, " << rejected << " rejected, " << identical
                               << " loaded identically");
    CHECK(rejected + identical == variants);
}

TEST_CASE("a controller file's errors name the line of a syntax error or an overflowing number", "[controllers]")
{
    const std::string text = shippedController("A-gru.json");
    std::string overflow = text;
    const std::size_t at = overflow.find("\"epochs\": ") + 10;
    overflow.replace(at, overflow.find(',', at) - at, "1e400");
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    CHECK_THROWS_WITH(parseModel(overflow, "o.json"),
                      Catch::Contains("o.json") && Catch::Contains("line " + std::to_string(line)) && Catch::Contains("overflow"));
    CHECK_THROWS_WITH(parseModel(std::string(100000, '['), "deep.json"), Catch::Contains("deep.json") && Catch::Contains("nested"));
}
