// A field table reads its fields in their units into SI, keeps defaults for what is absent, and
// refuses an unknown key, a wrong type, a value out of range or a missing doc string, naming the
// file, the field, the value and what is allowed.
#include "sinterbed/config/field_table.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace sinterbed::config {
namespace {

struct Pot {
    double diameter = -1;
    std::optional<double> suction;
    int ranks = -1;
    bool wet = false;
    std::string law;
    bool twoWay = false;
};

FieldTable<Pot> potTable()
{
    FieldTable<Pot> t("pot", "a test table");
    t.number("diameter_mm", &Pot::diameter, unit::millimetre, Range{1, 5000}, 70, "inner diameter");
    t.number("suction_mm_h2o", &Pot::suction, unit::millimetreOfWater, Range{1, 1e5, false, false}, "the pot's", "suction");
    t.whole<int>("ranks", &Pot::ranks, Range{1, 64}, 1, "ranks");
    t.flag("wet", &Pot::wet, true, "moist granules");
    t.choice<std::string>("law", &Pot::law, {{"hertz", "hertz"}, {"linear", "linear"}}, "hertz", "contact law");
    t.choice<bool>("coupling", &Pot::twoWay, {{"one-way", false}, {"two-way", true}}, false, "coupling");
    return t;
}

Pot read(const std::string& text)
{
    const toml::table root = toml::parse(text);
    Pot p;
    const auto t = potTable();
    t.applyDefaults(p);
    t.read(root["pot"].as_table(), p, "r.toml");
    return p;
}

std::string errorOf(const std::string& text)
{
    try {
        read(text);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(FieldTable, AbsentFieldsTakeTheirDefaultsInSi)
{
    const Pot p = read("[pot]\n");
    EXPECT_DOUBLE_EQ(p.diameter, 0.070);
    EXPECT_FALSE(p.suction.has_value());
    EXPECT_EQ(p.ranks, 1);
    EXPECT_TRUE(p.wet);
    EXPECT_EQ(p.law, "hertz");
    EXPECT_FALSE(p.twoWay);
}

TEST(FieldTable, GivenFieldsAreConvertedFromTheirUnits)
{
    const Pot p = read("[pot]\ndiameter_mm = 140\nsuction_mm_h2o = 1000\nranks = 4.0\nwet = false\nlaw = \"linear\"\n"
                       "coupling = \"two-way\"\n");
    EXPECT_DOUBLE_EQ(p.diameter, 0.140);
    EXPECT_DOUBLE_EQ(*p.suction, 9806.65);  // 1000 mm of water at 9.80665 m/s2
    EXPECT_EQ(p.ranks, 4);
    EXPECT_FALSE(p.wet);
    EXPECT_EQ(p.law, "linear");
    EXPECT_TRUE(p.twoWay);
}

TEST(FieldTable, BadValuesAreRefusedNamingFileFieldValueAndWhatIsAllowed)
{
    EXPECT_EQ(errorOf("[pot]\ndiameter_mm = 0.5\n"), "r.toml: pot.diameter_mm = 0.5: allowed [1, 5000] mm");
    EXPECT_EQ(errorOf("[pot]\ndiameter_mm = \"wide\"\n"), "r.toml: pot.diameter_mm = \"wide\": allowed a number, [1, 5000] mm");
    EXPECT_EQ(errorOf("[pot]\nranks = 2.5\n"), "r.toml: pot.ranks = 2.5: allowed a whole number, [1, 64]");
    EXPECT_EQ(errorOf("[pot]\nwet = 1\n"), "r.toml: pot.wet = 1: allowed true or false");
    EXPECT_EQ(errorOf("[pot]\nlaw = \"jkr\"\n"), "r.toml: pot.law = \"jkr\": allowed \"hertz\", \"linear\"");
    EXPECT_EQ(errorOf("[pot]\nlaw = \"\"\n"), "r.toml: pot.law = \"\": allowed a non-empty string");
    EXPECT_EQ(errorOf("[pot]\ndiametre_mm = 70\n"),
              "r.toml: unknown key pot.diametre_mm: allowed diameter_mm, suction_mm_h2o, ranks, wet, law, coupling");
}

TEST(FieldTable, InfiniteAndNanAreOutOfEveryRange)
{
    EXPECT_EQ(errorOf("[pot]\ndiameter_mm = inf\n"), "r.toml: pot.diameter_mm = inf: allowed [1, 5000] mm");
    EXPECT_EQ(errorOf("[pot]\ndiameter_mm = nan\n"), "r.toml: pot.diameter_mm = nan: allowed [1, 5000] mm");
}

TEST(FieldTable, ValuesSetInCodeAreCheckedInTheFieldsOwnUnit)
{
    const auto t = potTable();
    Pot p;
    t.applyDefaults(p);
    EXPECT_NO_THROW(t.check(p, ""));
    p.diameter = 6.0;  // m: a 6000 mm pot
    try {
        t.check(p, "--diameter-mm");
        FAIL() << "a 6 m pot accepted";
    } catch (const ConfigError& e) {
        EXPECT_STREQ(e.what(), "--diameter-mm: pot.diameter_mm = 6000: allowed [1, 5000] mm");
    }
}

TEST(FieldTable, WordsSetInCodeAreCheckedAgainstTheOptions)
{
    const auto t = potTable();
    Pot p;
    t.applyDefaults(p);
    p.law = "linear";
    EXPECT_NO_THROW(t.check(p, ""));
    p.law = "Hertz";  // the options are case-sensitive, as a file's are
    try {
        t.check(p, "--law");
        FAIL() << "a word no option names accepted";
    } catch (const ConfigError& e) {
        EXPECT_STREQ(e.what(), "--law: pot.law = \"Hertz\": allowed \"hertz\", \"linear\"");
    }
}

TEST(FieldTable, OpenEndsAndAZeroForNoneAreHonoured)
{
    const Range unitInterval{0, 1, true, false};
    EXPECT_FALSE(unitInterval.contains(0));
    EXPECT_TRUE(unitInterval.contains(1));
    EXPECT_EQ(unitInterval.text(""), "(0, 1]");
    const Range zeroOrCell{0.1, 1000, false, false, true};
    EXPECT_TRUE(zeroOrCell.contains(0));
    EXPECT_FALSE(zeroOrCell.contains(0.05));
    EXPECT_EQ(zeroOrCell.text("mm"), "0 or [0.1, 1000] mm");
}

TEST(FieldTable, AFieldWithoutADocStringOrDeclaredTwiceIsAProgrammingError)
{
    FieldTable<Pot> t("pot", "a test table");
    EXPECT_THROW(t.number("diameter_mm", &Pot::diameter, unit::millimetre, Range{1, 5000}, 70, ""), std::logic_error);
    t.number("diameter_mm", &Pot::diameter, unit::millimetre, Range{1, 5000}, 70, "inner diameter");
    EXPECT_THROW(t.number("diameter_mm", &Pot::diameter, unit::millimetre, Range{1, 5000}, 70, "again"), std::logic_error);
}

TEST(FieldTable, TheReferenceListsEveryFieldWithItsUnitDefaultAndRange)
{
    const std::string md = markdownReference({potTable().docs()});
    EXPECT_NE(md.find("### [pot]"), std::string::npos);
    EXPECT_NE(md.find("| `pot.diameter_mm` | mm | 70 | [1, 5000] mm | inner diameter |"), std::string::npos) << md;
    EXPECT_NE(md.find("| `pot.suction_mm_h2o` | mm H2O | the pot's | [1, 100000] mm H2O | suction |"), std::string::npos) << md;
    EXPECT_NE(md.find("| `pot.law` |  | `hertz` | `hertz`, `linear` | contact law |"), std::string::npos) << md;
}

}  // namespace
}  // namespace sinterbed::config
