// Named numeric parameters of one contact law (its `*_params` table in the recipe). Each law
// declares its parameters once, with their units, ranges and defaults (LawParam), where it is
// registered; the values are checked against that declaration before the law is built, so a
// law reads only values that are present and in range, and the reference lists the same
// declaration.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sinterbed::dem {

/// One parameter of a law: its key, unit, closed range, default (none: required, or set by the
/// recipe where `absent` says so) and meaning.
struct LawParam {
    const char* key;
    const char* unit;
    double lo, hi;
    std::optional<double> def;
    const char* doc;
    const char* absent = "required";
};
using LawParamList = std::vector<LawParam>;

class LawParams {
public:
    explicit LawParams(std::string path = {}) : path_(std::move(path)) {}
    void set(const std::string& key, double value) { values_[key] = value; }
    bool has(const std::string& key) const { return values_.count(key) != 0; }
    const std::string& path() const { return path_; }

    /// Holds the values to `declared`: a key it does not declare, a value outside its range or
    /// a required one absent is a RecipeError naming the field, the value and what is allowed;
    /// an absent key takes its default. Checking twice changes nothing.
    void check(const LawParamList& declared);
    /// A checked parameter's value; reading one that was neither given nor defaulted is a
    /// programming error (std::logic_error).
    double value(const std::string& key) const;

private:
    std::string path_;
    std::map<std::string, double> values_;
};

} // namespace sinterbed::dem
