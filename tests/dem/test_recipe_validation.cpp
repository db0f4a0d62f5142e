// Every validated recipe field rejects a bad value with a message that names
// the field. Each case edits one line of a valid recipe.
#include "sinterbed/dem/recipe.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace sinterbed::dem;

namespace {

const std::string kValid = R"(seed = 3
[[materials]]
name = "glass"
density = 2500
youngs_modulus = 1e7
poisson_ratio = 0.25
liquid_fraction = 0.0
[[interactions]]
materials = ["glass", "glass"]
pairs = "both"
normal = "hertz"
tangential = "history"
rolling = "none"
adhesion = "none"
restitution = 0.77
friction = 0.39
rolling_friction = 0.0
[pot]
diameter = 0.07
height = 0.2
wall_material = "glass"
grid_material = "glass"
top_plane = false
top_material = "glass"
[particles]
material = "glass"
diameter = 0.003
[pour]
zone_radius = 0.033
zone_bottom = 0.16
zone_top = 0.198
mass_rate = 1.0
batch_interval = 0.035
initial_velocity = -1.0
max_attempts = 200
target_count = 1000
[settle]
min_time = 0.1
max_time = 1.0
kinetic_energy_per_particle = 1e-9
max_speed = 1e-3
check_interval = 0.01
[time_step]
safety_rayleigh = 0.15
safety_contact = 0.1
fixed = 0.0
impact_speed = 3.0
[neighbor]
skin = 0.25
[output]
checkpoint_interval = 0.0
vtp = true
[embedding]
enabled = false
min_size_ratio = 4.0
overlap_of_radius = 0.2
[checks]
max_overlap_ratio = 0.3
max_speed = 0.0
)";

struct Case {
    std::string from, to, field;
};

std::string edit(const std::string& text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.substr(0, at) + to + text.substr(at + from.size());
}

} // namespace

TEST(Recipe, ValidRecipeParses)
{
    const Recipe r = parseRecipe(kValid);
    EXPECT_EQ(r.materials.size(), 1u);
    EXPECT_EQ(r.interactions.size(), 2u); // particle-particle and particle-wall
    EXPECT_EQ(r.pour.targetCount, 1000u);
}

class RecipeField : public ::testing::TestWithParam<Case> {};

TEST_P(RecipeField, BadValueIsRejectedNamingTheField)
{
    const Case& c = GetParam();
    try {
        parseRecipe(edit(kValid, c.from, c.to));
        FAIL() << "accepted: " << c.to;
    } catch (const RecipeError& e) {
        EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << "message: " << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    EveryField, RecipeField,
    ::testing::Values(
        Case{"seed = 3", "seed = -3", "seed"}, Case{"seed = 3", "seed = \"x\"", "seed"},
        Case{"name = \"glass\"", "name = \"\"", "materials[0].name"},
        Case{"density = 2500", "density = -1", "materials[0].density"},
        // no default: glass's 2500 kg/m3 would silently be a sinter granule's density
        Case{"density = 2500\n", "", "materials[0].density"},
        Case{"youngs_modulus = 1e7", "youngs_modulus = 0", "materials[0].youngs_modulus"},
        Case{"poisson_ratio = 0.25", "poisson_ratio = 0.6", "materials[0].poisson_ratio"},
        Case{"liquid_fraction = 0.0", "liquid_fraction = 2", "materials[0].liquid_fraction"},
        Case{"materials = [\"glass\", \"glass\"]", "materials = [\"glass\", \"sand\"]", "interactions[0].materials[1]"},
        Case{"pairs = \"both\"", "pairs = \"all\"", "interactions[0].pairs"},
        Case{"normal = \"hertz\"", "normal = \"hooke\"", "interactions[0].normal"},
        Case{"tangential = \"history\"", "tangential = \"x\"", "interactions[0].tangential"},
        Case{"rolling = \"none\"", "rolling = \"cdt\"", "interactions[0].rolling"},
        Case{"adhesion = \"none\"", "adhesion = \"glue\"", "interactions[0].adhesion"},
        Case{"adhesion = \"none\"", "adhesion = \"linear-cohesion\"", "adhesion_params.pull_off_force"},
        // law parameters, each out of its range (a sub-table of the interaction)
        Case{"normal = \"hertz\"", "normal = \"linear\"\nnormal_params = { reference_speed = -1.0 }",
             "normal_params.reference_speed"},
        Case{"normal = \"hertz\"", "normal = \"linear\"\nnormal_params = { stiffness = -5.0 }", "normal_params.stiffness"},
        Case{"normal = \"hertz\"", "normal = \"linear\"\nnormal_params = { tangential_ratio = 20.0 }",
             "normal_params.tangential_ratio"},
        Case{"normal = \"hertz\"", "normal = \"linear\"\nnormal_params = { tangential_damping = -1.0 }",
             "normal_params.tangential_damping"},
        Case{"rolling = \"none\"", "rolling = \"elastic-plastic\"\nrolling_params = { damping = -1.0 }",
             "rolling_params.damping"},
        Case{"adhesion = \"none\"", "adhesion = \"force-fraction\"\nadhesion_params = { force_fraction = 0.1, distance = -1.0 }",
             "adhesion_params.distance"},
        Case{"adhesion = \"none\"", "adhesion = \"jkr-simplified\"\nadhesion_params = { cohesion_energy_density = -1.0 }",
             "adhesion_params.cohesion_energy_density"},
        Case{"adhesion = \"none\"", "adhesion = \"linear-cohesion\"\nadhesion_params = { pull_off_force = 1e-3, pull_off_distance = 0.0 }",
             "adhesion_params.pull_off_distance"},
        Case{"restitution = 0.77", "restitution = 1.5", "interactions[0].restitution"},
        Case{"friction = 0.39", "friction = -0.1", "interactions[0].friction"},
        Case{"rolling_friction = 0.0", "rolling_friction = -1", "interactions[0].rolling_friction"},
        Case{"diameter = 0.07", "diameter = 0", "pot.diameter"},
        Case{"height = 0.2", "height = -1", "pot.height"},
        Case{"wall_material = \"glass\"", "wall_material = \"steel\"", "pot.wall_material"},
        Case{"grid_material = \"glass\"", "grid_material = 3", "pot.grid_material"},
        Case{"top_plane = false", "top_plane = 1", "pot.top_plane"},
        Case{"top_material = \"glass\"", "top_material = \"x\"", "pot.top_material"},
        Case{"material = \"glass\"\ndiameter", "material = \"ore\"\ndiameter", "particles.material"},
        Case{"diameter = 0.003", "diameter = 0.05", "particles.diameter"},
        Case{"diameter = 0.003", "sieve = [ { lower = 0.002, upper = 0.001, mass_fraction = 1.0 } ]",
             "particles.sieve[0].upper"},
        Case{"diameter = 0.003", "sieve = [ { lower = 0.002, upper = 0.003, mass_fraction = 0.5 } ]",
             "particles.sieve"},
        Case{"diameter = 0.003", "", "particles"},
        Case{"diameter = 0.003", "sieve = [ { lower = 0.0, upper = 0.003, mass_fraction = 1.0 } ]",
             "particles.sieve[0].lower"},
        Case{"diameter = 0.003", "sieve = [ { lower = 0.002, upper = 0.003, mass_fraction = 1.5 } ]",
             "particles.sieve[0].mass_fraction"},
        Case{"diameter = 0.003", "sieve = [ { lower = 0.002, upper = 0.003, mass_fraction = 1.0 } ]\n"
                                 "within_class = \"uniform\"", "particles.within_class"},
        Case{"zone_radius = 0.033", "zone_radius = 0.5", "pour.zone_radius"},
        Case{"zone_bottom = 0.16", "zone_bottom = 0.3", "pour.zone_bottom"},
        Case{"zone_top = 0.198", "zone_top = 0.25", "pour.zone_top"},
        Case{"mass_rate = 1.0", "mass_rate = 0", "pour.mass_rate"},
        Case{"batch_interval = 0.035", "batch_interval = -1", "pour.batch_interval"},
        Case{"initial_velocity = -1.0", "initial_velocity = 2.0", "pour.initial_velocity"},
        Case{"max_attempts = 200", "max_attempts = 0", "pour.max_attempts"},
        Case{"max_attempts = 200", "max_attempts = 200\nfollow_gap = 0.5", "pour.follow_gap"},
        // a zone that follows the bed needs particles leaving it fast enough not to be taken for the bed top
        Case{"initial_velocity = -1.0", "initial_velocity = -0.3\nfollow_gap = 0.01",
             "pour.initial_velocity = -0.3: with pour.follow_gap"},
        Case{"target_count = 1000", "target_count = 0", "pour.target_count"},
        Case{"target_count = 1000", "target_mass = -1.0", "pour.target_mass"},
        Case{"target_count = 1000", "target_height = 0.5", "pour.target_height"},
        Case{"target_count = 1000", "", "pour"},
        Case{"min_time = 0.1", "min_time = -1", "settle.min_time"},
        Case{"max_time = 1.0", "max_time = 0.01", "settle.max_time"},
        Case{"kinetic_energy_per_particle = 1e-9", "kinetic_energy_per_particle = -1", "settle.kinetic_energy_per_particle"},
        Case{"max_speed = 1e-3", "max_speed = -1", "settle.max_speed"},
        Case{"check_interval = 0.01", "check_interval = 0", "settle.check_interval"},
        Case{"safety_rayleigh = 0.15", "safety_rayleigh = 2", "time_step.safety_rayleigh"},
        Case{"safety_contact = 0.1", "safety_contact = 0", "time_step.safety_contact"},
        Case{"fixed = 0.0", "fixed = -1e-5", "time_step.fixed"},
        Case{"impact_speed = 3.0", "impact_speed = -3", "time_step.impact_speed"},
        Case{"skin = 0.25", "skin = 0", "neighbor.skin"},
        Case{"checkpoint_interval = 0.0", "checkpoint_interval = -1", "output.checkpoint_interval"},
        Case{"vtp = true", "vtp = \"yes\"", "output.vtp"},
        Case{"max_overlap_ratio = 0.3", "max_overlap_ratio = 50", "checks.max_overlap_ratio"},
        Case{"enabled = false", "enabled = 1", "embedding.enabled"},
        Case{"min_size_ratio = 4.0", "min_size_ratio = 1.0", "embedding.min_size_ratio"},
        Case{"overlap_of_radius = 0.2", "overlap_of_radius = 0", "embedding.overlap_of_radius"},
        Case{"enabled = false\nmin_size_ratio = 4.0\noverlap_of_radius = 0.2",
             "enabled = true\nmin_size_ratio = 4.0\noverlap_of_radius = 0.5", "embedding.overlap_of_radius"},
        Case{"max_speed = 0.0\n", "max_speed = -5.0\n", "checks.max_speed"},
        Case{"skin = 0.25", "skin = 0.25\nskn = 1", "neighbor.skn"},
        Case{"seed = 3", "seed = 3\n[bogus]\nx = 1", "bogus"},
        Case{"rolling_friction = 0.0", "rolling_friction = 0.0\n[interactions.normal_params]\nstiffnes = 5", "normal_params.stiffnes"},
        Case{"[pot]", "[pot\n", "TOML syntax error"},
        // a step of 1e-300 s: a pack that never ends (a nanosecond is the shortest)
        Case{"fixed = 0.0", "fixed = 1e-300", "time_step.fixed = 1e-300: allowed 0 or [1e-09, 1] s"},
        Case{"fixed = 0.0", "fixed = 5e-10", "time_step.fixed"},
        // a checkpoint or a snapshot at every step of the pack
        Case{"checkpoint_interval = 0.0", "checkpoint_interval = 1e-300", "output.checkpoint_interval = 1e-300: allowed 0 or"},
        Case{"checkpoint_interval = 0.0", "checkpoint_interval = 1e300", "output.checkpoint_interval"},
        Case{"vtp = true", "vtp = true\nsnapshot_interval = 1e-6", "output.snapshot_interval = 1e-06: allowed 0 or"},
        // targets the pot (70 x 200 mm, 0.77 l) cannot hold, even as solid glass: a pour that never ends
        Case{"target_count = 1000", "target_count = 100000000", "pour.target_count = 100000000: 100000000 particles of at least 3 mm"},
        Case{"target_count = 1000", "target_mass = 100.0", "pour.target_mass = 100 kg"},
        // 1000 beads of 3 mm glass (35 g) at 1 ug/s: 3.5e4 s of pouring
        Case{"mass_rate = 1.0", "mass_rate = 1e-9", "pour.mass_rate = 1e-09 kg/s: the pour's target"},
        Case{"max_time = 1.0", "max_time = 1e300", "settle.max_time"}));

// A pour ends at whichever target it reaches first: a count the pot cannot hold is no error
// beside a target height, which the pour can reach.
TEST(Recipe, AnUnreachableCountBesideAReachableTargetIsAccepted)
{
    const Recipe r = parseRecipe(edit(kValid, "target_count = 1000", "target_count = 100000000\ntarget_height = 0.05"));
    EXPECT_EQ(r.pour.targetCount, 100000000u);
    // the largest count that fits the pot as solid glass: 0.7697 l / 14.14 mm3 = 54,433 beads
    EXPECT_NO_THROW(parseRecipe(edit(kValid, "target_count = 1000", "target_count = 54000")));
    EXPECT_THROW(parseRecipe(edit(kValid, "target_count = 1000", "target_count = 55000")), RecipeError);
}

// 0 keeps its meaning (from the criteria, no checkpoint, no snapshots).
TEST(Recipe, ZeroStaysNoneForTheStepAndTheIntervals)
{
    const Recipe r = parseRecipe(kValid);
    EXPECT_EQ(r.fixedTimeStep, 0.0);
    EXPECT_EQ(r.checkpointInterval, 0.0);
    EXPECT_EQ(r.snapshotInterval, 0.0);
    const Recipe q = parseRecipe(edit(edit(kValid, "fixed = 0.0", "fixed = 1e-6"), "checkpoint_interval = 0.0",
                                      "checkpoint_interval = 0.001"));
    EXPECT_EQ(q.fixedTimeStep, 1e-6);
    EXPECT_EQ(q.checkpointInterval, 0.001);
}

// A fixed step far below the Rayleigh time of the smallest particles resolves no contact
// better than the criteria's smallest step (1e-3 of it); it only makes the pack longer.
// 3 mm glass of E = 10 MPa, nu = 0.25: t_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) = 128.4 us.
TEST(Recipe, FixedStepFarBelowTheRayleighTimeIsRefused)
{
    const double r = 0.0015, G = 1e7 / (2 * 1.25);
    const double tR = M_PI * r * std::sqrt(2500 / G) / (0.1631 * 0.25 + 0.8766);
    ASSERT_NEAR(tR, 128.4e-6, 0.1e-6);
    {
        DemSystem sys;
        const Recipe ok = parseRecipe(edit(kValid, "fixed = 0.0", "fixed = 2e-7"), "dir/pack_recipe.toml");
        EXPECT_NO_THROW(buildSystem(ok, sys)); // above 1e-3 t_R = 1.28e-7 s
        EXPECT_EQ(sys.dt, 2e-7);
    }
    DemSystem sys;
    const Recipe slow = parseRecipe(edit(kValid, "fixed = 0.0", "fixed = 1e-7"), "dir/pack_recipe.toml");
    try {
        buildSystem(slow, sys);
        FAIL() << "a step of 1e-7 s, below 1e-3 t_R, was taken";
    } catch (const RecipeError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("dir/pack_recipe.toml: time_step.fixed = 1e-07 s: below 0.001 of the Rayleigh time", 0), 0u) << m;
        EXPECT_NE(m.find("0.0001284 s"), std::string::npos) << m;
    }
}

// A string value is shown as the message shows any value: control characters escaped (a NUL
// cut the message, an escape sequence reached the terminal), and a long one cut.
TEST(Recipe, StringValuesInMessagesAreEscapedAndCut)
{
    auto message = [](const std::string& text) {
        try {
            parseRecipe(text);
        } catch (const RecipeError& e) {
            return std::string(e.what());
        }
        ADD_FAILURE() << "accepted";
        return std::string();
    };
    auto noControl = [](const std::string& m) {
        return std::none_of(m.begin(), m.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
    };
    const std::string escaped = message(edit(kValid, "normal = \"hertz\"", "normal = \"a\\u001b[31mred\\u0000tail\""));
    EXPECT_NE(escaped.find("interactions[0].normal = \"a\\u001b[31mred\\u0000tail\": allowed `hertz`"), std::string::npos)
        << escaped;
    EXPECT_TRUE(noControl(escaped)) << escaped;

    const std::string longValue(100 * 1024, 'x');
    const std::string cut = message(edit(kValid, "pairs = \"both\"", "pairs = \"" + longValue + "\""));
    EXPECT_LT(cut.size(), 400u) << cut.substr(0, 400);
    EXPECT_NE(cut.find("interactions[0].pairs = \"" + std::string(80, 'x') + "... (102400 characters)\""),
              std::string::npos)
        << cut.substr(0, 400);

    // a material's name comes back in the list of names allowed, and an unknown key as its field
    const std::string names = message(edit(edit(kValid, "name = \"glass\"", "name = \"gl\\u001bass\""),
                                           "materials = [\"glass\", \"glass\"]", "materials = [\"glass\", \"sand\"]"));
    EXPECT_NE(names.find("allowed one of \"gl\\u001bass\""), std::string::npos) << names;
    EXPECT_TRUE(noControl(names)) << names;
    const std::string key = message(edit(kValid, "skin = 0.25", "skin = 0.25\n\"sk\\u001b[2J\" = 1"));
    EXPECT_NE(key.find("unknown key neighbor.sk\\u001b[2J: allowed skin"), std::string::npos) << key;
    // an array holding a long string is cut too
    const std::string array = message(edit(kValid, "vtp = true", "vtp = [\"" + longValue + "\"]"));
    EXPECT_LT(array.size(), 400u) << array.substr(0, 400);
    EXPECT_NE(array.find("output.vtp = "), std::string::npos) << array.substr(0, 400);
}

// Every message starts with the recipe's file, so that `sinterbed run` names the pack recipe
// it wrote; loadRecipe gives the path it read.
TEST(Recipe, MessagesStartWithTheFile)
{
    try {
        parseRecipe(edit(kValid, "zone_bottom = 0.16", "zone_bottom = { a = 1 }"), "out/pack_recipe.toml");
        FAIL() << "accepted";
    } catch (const RecipeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("out/pack_recipe.toml: pour.zone_bottom = ", 0), 0u) << e.what();
    }
    try {
        parseRecipe("[pot\n", "out/pack_recipe.toml");
        FAIL() << "accepted";
    } catch (const RecipeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("out/pack_recipe.toml: TOML syntax error at line 1", 0), 0u) << e.what();
    }
    const std::string path = (std::filesystem::temp_directory_path() / "sinterbed_recipe_names_file.toml").string();
    std::ofstream(path) << edit(kValid, "friction = 0.39", "friction = -0.1");
    try {
        loadRecipe(path);
        FAIL() << "accepted";
    } catch (const RecipeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": interactions[0].friction = -0.1", 0), 0u) << e.what();
    }
    std::filesystem::remove(path);
    try {
        loadRecipe(path);
        FAIL() << "read a missing file";
    } catch (const RecipeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
}

// The reference and the parser are one declaration: every key the reference lists for a table
// is read, and refuses a value of the wrong type naming that very field, and a key it does not
// list is refused as unknown.
TEST(Recipe, EveryKeyTheReferenceListsIsReadAndCheckedByTheParser)
{
    toml::table valid = toml::parse(kValid);
    valid.insert("engine", toml::table{});
    // A table's entry in the file, and the path its messages name.
    auto entry = [&](toml::table& root, const std::string& table, std::string& shown) -> toml::table* {
        shown = table;
        if (table == "materials" || table == "interactions") {
            shown = table + "[0]";
            return root[table][0].as_table();
        }
        if (table == "materials.shape") {
            shown = "materials[0].shape";
            auto* m = root["materials"][0].as_table();
            m->insert_or_assign("shape", toml::table{{"kind", "polyhedron"}, {"corners", 8}});
            return m->get("shape")->as_table();
        }
        return root[table].as_table();
    };
    // The top level, the sieve's inline tables, the law parameters and the STL walls (which need
    // a mesh file) have tests of their own.
    auto skipped = [](const std::string& table) {
        return table.empty() || table == "particles.sieve" || table == "walls" || table.find("_params") != std::string::npos;
    };
    int checked = 0;
    for (const auto& doc : packRecipeDocs()) {
        for (const auto& f : doc.fields) {
            if (skipped(f.table)) continue;
            toml::table root = valid;
            std::string shown;
            toml::table* t = entry(root, f.table, shown);
            ASSERT_NE(t, nullptr) << f.table;
            // the wrong type for each field: a string where a table is allowed, else a table
            const bool takesTable = f.allowed.find("table") != std::string::npos;
            if (takesTable) t->insert_or_assign(f.key, "not a table");
            else t->insert_or_assign(f.key, toml::table{{"a", 1}});
            std::ostringstream text;
            text << root;
            try {
                parseRecipe(text.str());
                ADD_FAILURE() << shown << "." << f.key << " took a value of the wrong type";
            } catch (const RecipeError& e) {
                const std::string m = e.what();
                EXPECT_NE(m.find(shown + "." + f.key + " = "), std::string::npos) << m;
                EXPECT_EQ(m.find("unknown key"), std::string::npos) << m;
            }
            ++checked;
        }
        if (doc.fields.empty() || skipped(doc.fields.front().table)) continue;
        toml::table root = valid;
        std::string shown;
        entry(root, doc.fields.front().table, shown)->insert_or_assign("undocumented_key", 1);
        std::ostringstream text;
        text << root;
        try {
            parseRecipe(text.str());
            ADD_FAILURE() << shown << ".undocumented_key accepted";
        } catch (const RecipeError& e) {
            EXPECT_NE(std::string(e.what()).find("unknown key " + shown + ".undocumented_key"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_GT(checked, 60);
}

// Each law's parameters are its declared ones: the reference lists them, a value outside the
// declared range is refused naming it, and an absent one takes the declared default.
TEST(Recipe, LawParametersAreTheDeclaredOnes)
{
    bool listed = false;
    for (const auto& doc : packRecipeDocs())
        if (doc.heading == "[interactions.adhesion_params] with adhesion = \"linear-cohesion\"") {
            listed = true;
            ASSERT_EQ(doc.fields.size(), 2u);
            EXPECT_EQ(doc.fields[0].key, "pull_off_force");
            EXPECT_EQ(doc.fields[0].unit, "N");
        }
    EXPECT_TRUE(listed);
    const std::string law = "adhesion = \"linear-cohesion\"\nadhesion_params = { pull_off_force = 2e6, pull_off_distance = 1e-4 }";
    try {
        parseRecipe(edit(kValid, "adhesion = \"none\"", law));
        FAIL() << "a pull-off force of 2 MN accepted";
    } catch (const RecipeError& e) {
        EXPECT_NE(std::string(e.what()).find("interactions[0].adhesion_params.pull_off_force = 2e+06: allowed [1e-15, 1e+06] N"),
                  std::string::npos)
            << e.what();
    }
    const Recipe r = parseRecipe(edit(kValid, "normal = \"hertz\"", "normal = \"linear\""));
    DemSystem sys;
    buildSystem(r, sys);
    EXPECT_DOUBLE_EQ(sys.interactions[0].spec().normal.params.value("tangential_ratio"), 2.0 / 7.0);
}

// The force loop is a recipe key: auto takes the fused loop where the laws allow it, the other
// two words choose per-pair coefficients or the law-by-law path; LAMMPS has no such choice.
TEST(Recipe, TheForceLoopIsChosenByTheEngineTable)
{
    struct Expect {
        const char* word;
        bool fused, uniform;
        const char* loop;
    };
    for (const Expect& e : {Expect{"auto", true, true, "fused hertz-history"},
                            Expect{"fused-per-pair", true, false, "fused hertz-history"},
                            Expect{"generic", false, false, "generic"}}) {
        const Recipe r = parseRecipe(kValid + "[engine]\nforce_loop = \"" + e.word + "\"\n");
        DemSystem sys;
        buildSystem(r, sys);
        EXPECT_EQ(sys.fusedKernel, e.fused) << e.word;
        EXPECT_EQ(sys.uniformFastPath, e.uniform) << e.word;
        EXPECT_EQ(sys.forceLoop(), e.loop) << e.word;
    }
    try {
        parseRecipe(kValid + "[engine]\nkind = \"lammps\"\nforce_loop = \"generic\"\n");
        FAIL() << "a force loop for LAMMPS accepted";
    } catch (const RecipeError& e) {
        EXPECT_NE(std::string(e.what()).find("engine.force_loop = \"generic\": allowed only with kind = \"sinterbed\""),
                  std::string::npos)
            << e.what();
    }
}
