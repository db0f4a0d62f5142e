#pragma once
// What one field of a recipe table is, apart from where it is stored: its unit, its allowed
// range, and what the reference and the error messages say of it.

#include <stdexcept>
#include <string>
#include <vector>

namespace sinterbed::config {

/// A recipe that cannot be read: the message names the file, the field, the value and what is allowed.
struct ConfigError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// The unit a field is written in, and the factor that makes its value SI.
struct Unit {
    const char* name;
    double toSi;
};

namespace unit {
inline constexpr Unit none{"", 1.0};
inline constexpr Unit millimetre{"mm", 1e-3};
inline constexpr Unit second{"s", 1.0};
inline constexpr Unit pascal{"Pa", 1.0};
inline constexpr Unit kilogramPerSecond{"kg/s", 1.0};
inline constexpr Unit metrePerSecond{"m/s", 1.0};
inline constexpr Unit kelvin{"K", 1.0};
inline constexpr Unit kilogramPerCubicMetre{"kg/m3", 1.0};
// 1 mm of water at standard gravity (9.80665 m/s2) and 1000 kg/m3.
inline constexpr Unit millimetreOfWater{"mm H2O", 9.80665};
}  // namespace unit

/// The values a number may take, in the unit the file writes it in.
struct Range {
    double lo;
    double hi;
    bool loOpen = false;  ///< lo itself not allowed
    bool hiOpen = false;
    bool zeroToo = false; ///< 0 allowed besides [lo, hi] (a field's "none")

    bool contains(double v) const;
    /// "[1, 5000] mm", "(0, 1]", "0 or [0.001, 5] mm"
    std::string text(const char* unit) const;
};

/// What the reference lists of a field, and what its messages are built from.
struct FieldDoc {
    std::string table;        ///< "pot"
    std::string key;          ///< "diameter_mm"
    std::string unit;         ///< "mm", or empty
    std::string allowed;      ///< "1 .. 5000 mm", "`velocity`, `suction`"
    std::string defaultValue; ///< as the file would write it, or what applies when it is absent
    std::string doc;          ///< what the field means
};

/// One table of a file as the reference lists it: a heading and its fields.
struct TableDoc {
    std::string heading;  ///< "[material]", "[[materials]]", "[adhesion] law = \"capillary_bridge\""
    std::vector<FieldDoc> fields;
};

/// "table.key", or "key" for a field of the file's top level (an empty table name).
std::string dotted(const std::string& table, const std::string& key);

/// A number as a message or the reference shows it: "%g", with "inf" and "nan" spelt so.
std::string numberText(double v);

/// A string value as a message shows it: quoted, control characters escaped, cut when long.
std::string quotedText(const std::string& v);

/// The error for one field: "<source>: <table>.<key> = <value>: allowed <allowed>"; no
/// source (values set in code) leaves the prefix out.
[[noreturn]] void refuseField(const std::string& source, const std::string& table, const std::string& key,
                              const std::string& shownValue, const std::string& allowed);

/// The error for a required field that is absent: "<source>: <table>.<key> is missing: allowed <allowed>".
[[noreturn]] void refuseMissing(const std::string& source, const std::string& table, const std::string& key,
                                const std::string& allowed);

/// One table of the reference as Markdown: a heading and a row per field (key, unit, default,
/// allowed, meaning).
std::string markdownTable(const std::string& heading, const std::vector<FieldDoc>& fields);

/// The reference of the given tables, each headed by its name ("[pot]").
std::string markdownReference(const std::vector<std::vector<FieldDoc>>& tables);

}  // namespace sinterbed::config
