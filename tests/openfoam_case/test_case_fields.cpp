// The case recipe's field tables: the defaults are the pot-grate test's, every field is
// documented, keys an older recipe wrote are refused naming their new name, and choices set in
// code are checked like those read from a file.
#include "sinterbed/foamcase/case_fields.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sinterbed::foamcase;

namespace {

// A recipe file of its own per process (CTest runs tests side by side).
fs::path recipe(const std::string& name, const std::string& text)
{
    const fs::path dir = fs::temp_directory_path() / ("sinterbed_case_fields_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

std::string refusal(const fs::path& file)
{
    try {
        loadCaseRecipe(file);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "accepted";
}

// The unit each key suffix names (docs/user-guide/recipe-reference.md's convention).
const std::pair<const char*, const char*> kSuffixUnits[] = {
    {"_mm", "mm"}, {"_s", "s"}, {"_m_s", "m/s"}, {"_mm_h2o", "mm H2O"}, {"_k", "K"}, {"_pa", "Pa"}, {"_kg_m3", "kg/m3"}};

}  // namespace

TEST(CaseFields, ARecipeWithOnlyAPotTableIsThePotGrateTest)
{
    // The pot-grate study (validation/reference/pot_grate_study.json, docs/validation.md): a
    // 140 mm x 535 mm pot sucked at 1000 mm H2O (9806.65 Pa), air at 293.15 K and 1 atm, the
    // velocity drive at the base case's 0.68 m/s.
    const CaseSpec c = loadCaseRecipe(recipe("pot_only.toml", "[pot]\n"));
    EXPECT_DOUBLE_EQ(c.pot.diameter, 0.140);
    EXPECT_DOUBLE_EQ(c.pot.bedHeight, 0.535);
    EXPECT_DOUBLE_EQ(c.pot.plenum, 0.0);
    EXPECT_EQ(c.flow.drive, Drive::Velocity);
    EXPECT_DOUBLE_EQ(c.flow.superficialVelocity, 0.68);
    EXPECT_DOUBLE_EQ(c.flow.suction, 9806.65);
    EXPECT_DOUBLE_EQ(c.flow.ambientPressure, 101325.0);
    EXPECT_DOUBLE_EQ(c.flow.temperature, 293.15);
    EXPECT_EQ(c.flow.drag, "Gidaspow");
    EXPECT_EQ(c.bed.source, "prescribed");
    EXPECT_EQ(c.bed.coupling, "one-way");
    EXPECT_TRUE(c.solver.steady);
    // A spec built in code has the same defaults as one read from a recipe.
    const CaseSpec code;
    EXPECT_EQ(code.pot.diameter, c.pot.diameter);
    EXPECT_EQ(code.flow.suction, c.flow.suction);
    EXPECT_EQ(code.bed.decayLength, c.bed.decayLength);
    EXPECT_EQ(code.solver.transientDeltaT, c.solver.transientDeltaT);
}

TEST(CaseFields, RenamedKeysAreRefusedNamingTheNewName)
{
    const std::pair<const char*, const char*> renamed[] = {
        {"[flow]\nsuperficial_velocity = 0.68\n", "flow.superficial_velocity was renamed velocity_m_s"},
        {"[flow]\nsuction_mmH2O = 1000\n", "flow.suction_mmH2O was renamed suction_mm_h2o"},
        {"[flow]\ntemperature_K = 300\n", "flow.temperature_K was renamed temperature_k"},
        {"[flow]\nambient_pressure_Pa = 101325\n", "flow.ambient_pressure_Pa was renamed ambient_pressure_pa"},
        {"[flow]\ndensity = \"constant\"\n", "flow.density was renamed density_model"},
        {"[flow]\nrho = 1.2\n", "flow.rho was renamed density_kg_m3"},
        {"[bed]\ndem_time_per_exchange = 0.01\n", "bed.dem_time_per_exchange was renamed dem_time_per_exchange_s"},
        {"[solver]\nend_time = 0.5\n", "solver.end_time was renamed end_time_s"},
        {"[solver]\ndelta_t = 0.001\n", "solver.delta_t was renamed delta_t_s"},
    };
    for (const auto& [text, message] : renamed) {
        const fs::path file = recipe("renamed.toml", text);
        const std::string got = refusal(file);
        EXPECT_NE(got.find(file.string() + ": " + message), std::string::npos) << text << got;
    }
    // The new names are read, in their units.
    const CaseSpec c = loadCaseRecipe(recipe("new.toml", "[flow]\nvelocity_m_s = 0.9\ntemperature_k = 300\n"
                                                         "ambient_pressure_pa = 90000\ndensity_model = \"constant\"\n"
                                                         "density_kg_m3 = 1.1\n[bed]\ndem_time_per_exchange_s = 0.02\n"
                                                         "[solver]\nend_time_s = 0.2\ndelta_t_s = 0.002\n"));
    EXPECT_EQ(c.flow.superficialVelocity, 0.9);
    EXPECT_EQ(c.flow.temperature, 300);
    EXPECT_EQ(c.flow.ambientPressure, 90000);
    EXPECT_EQ(c.flow.density, "constant");
    EXPECT_EQ(c.flow.rho, 1.1);
    EXPECT_EQ(c.bed.demTimePerExchange, 0.02);
    EXPECT_EQ(c.solver.transientEndTime, 0.2);
    EXPECT_EQ(c.solver.transientDeltaT, 0.002);
}

TEST(CaseFields, UnknownTablesAndTablesGivenAsValuesAreRefused)
{
    EXPECT_NE(refusal(recipe("table.toml", "[pots]\ndiameter_mm = 70\n"))
                  .find("unknown table [pots]: allowed [pot], [mesh], [flow], [bed], [solver]"),
              std::string::npos);
    EXPECT_NE(refusal(recipe("value.toml", "pot = 70\n")).find("pot must be a table ([pot]), not a value"),
              std::string::npos);
}

TEST(CaseFields, EveryTableInstantiatesAndEveryFieldIsDocumented)
{
    // The tables' constructors refuse an empty doc string or a key declared twice.
    const auto docs = caseRecipeDocs();
    ASSERT_EQ(docs.size(), 5u);
    const char* names[] = {"pot", "mesh", "flow", "bed", "solver"};
    std::set<std::string> keys;
    for (std::size_t i = 0; i < docs.size(); ++i) {
        ASSERT_FALSE(docs[i].empty()) << names[i];
        for (const auto& f : docs[i]) {
            EXPECT_EQ(f.table, names[i]);
            EXPECT_GT(f.doc.size(), 10u) << f.key;
            EXPECT_FALSE(f.allowed.empty()) << f.key;
            EXPECT_FALSE(f.defaultValue.empty()) << f.key;
            keys.insert(f.table + "." + f.key);
            // A key that names a unit is written in it (the longest suffix: _m_s before _s).
            const std::string& k = f.key;
            std::string suffixUnit;
            std::size_t longest = 0;
            for (const auto& [suffix, unit] : kSuffixUnits) {
                const std::string sfx = suffix;
                if (k.size() > sfx.size() && k.compare(k.size() - sfx.size(), sfx.size(), sfx) == 0 &&
                    sfx.size() > longest) {
                    longest = sfx.size();
                    suffixUnit = unit;
                }
            }
            if (longest > 0) {
                EXPECT_EQ(f.unit, suffixUnit) << k;
            } else {
                EXPECT_TRUE(f.unit.empty()) << k << " is in " << f.unit << " but its key does not say so";
            }
        }
    }
    // No old name is still a key, and every new name is one.
    for (const RenamedKey& r : caseRecipeRenamedKeys()) {
        EXPECT_EQ(keys.count(std::string(r.table) + "." + r.old), 0u) << r.old;
        EXPECT_EQ(keys.count(std::string(r.table) + "." + r.now), 1u) << r.now;
    }
}

TEST(CaseFields, WordsSetInCodeAreCheckedAgainstTheTablesOptions)
{
    CaseSpec s;
    s.flow.density = "ideal";
    try {
        validate(s);
        FAIL() << "an unknown density model accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("flow.density_model = \"ideal\": allowed \"meanBedPressure\", \"constant\""),
                  std::string::npos)
            << e.what();
    }
    s = {};
    s.bed.endCells = "";
    EXPECT_THROW(validate(s), std::invalid_argument) << "an empty word is no option";
    s = {};
    s.flow.ergunPreset = "";  // no preset: the default, Ergun's own constants
    EXPECT_NO_THROW(validate(s));
}
