#include "sinterbed/dem/contact/law_params.hpp"

#include "sinterbed/config/field.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

namespace sinterbed::dem {
namespace {

std::string rangeText(const LawParam& p) { return config::Range{p.lo, p.hi}.text(p.unit); }

std::string keysOf(const LawParamList& declared)
{
    std::string keys;
    for (const LawParam& p : declared) keys += (keys.empty() ? "" : ", ") + std::string(p.key);
    return keys.empty() ? "none (this law has no parameters)" : keys;
}

} // namespace

void LawParams::check(const LawParamList& declared)
{
    for (const auto& [key, v] : values_) {
        const LawParam* p = nullptr;
        for (const LawParam& d : declared)
            if (key == d.key) p = &d;
        if (!p)
            throw RecipeError(fmt::format("unknown key {}.{}: allowed {}", path_, config::messageText(key),
                                          keysOf(declared)));
        if (!(std::isfinite(v) && v >= p->lo && v <= p->hi))
            throw RecipeError(fmt::format("{}.{} = {}: allowed {}", path_, key, config::numberText(v), rangeText(*p)));
    }
    for (const LawParam& d : declared)
        if (!has(d.key)) {
            if (!d.def) throw RecipeError(fmt::format("{}.{} is missing: allowed {}", path_, d.key, rangeText(d)));
            values_[d.key] = *d.def;
        }
}

double LawParams::value(const std::string& key) const
{
    const auto it = values_.find(key);
    if (it == values_.end()) throw std::logic_error("law parameter " + path_ + "." + key + " read before it was checked");
    return it->second;
}

} // namespace sinterbed::dem
