// The pack recipe's reader of one TOML table (recipe.cpp): typed fields with their
// ranges and defaults, every error naming the dotted field, the value and what is
// allowed, and the keys left unread reported as unknown.
#pragma once
#include "sinterbed/dem/types.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/core.h>
#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace sinterbed::dem::recipe_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

using config::messageText;

// A string from the recipe as a message repeats it: quoted, control characters escaped (a
// NUL would end the message, an escape sequence would reach the terminal), cut when long.
inline std::string quotedText(const std::string& text) { return '"' + messageText(text) + '"'; }

// A value as a message shows it; a table or array (which may hold a long string) is cut too.
inline std::string show(const toml::node& n)
{
    if (auto s = n.as_string()) return quotedText(s->get());
    std::ostringstream o;
    n.visit([&](const auto& v) { o << v; });
    return messageText(o.str());
}

inline std::string quotedList(const std::vector<std::string>& names)
{
    std::vector<std::string> shown;
    for (const auto& n : names) shown.push_back(messageText(n));
    return fmt::format("{}", fmt::join(shown, ", "));
}

// One TOML table with its dotted path; remembers which keys were read so
// that unknown (misspelt) keys are reported.
class Section {
public:
    Section(const toml::table* t, std::string path) : t_(t), path_(std::move(path)) {}
    bool present() const { return t_ != nullptr; }
    bool has(const std::string& k) const { return t_ && t_->contains(k); }
    // A key may be any quoted string, so it is escaped and cut like a value.
    std::string field(const std::string& k) const
    {
        return path_.empty() ? messageText(k) : path_ + "." + messageText(k);
    }

    /// 0 (the field's "none" or "automatic") or a number in [lo, hi]: a tiny positive value
    /// is no "none" but a step or an interval no run could take.
    double zeroOrNumber(const std::string& k, double lo, double hi, const char* unit)
    {
        used_.insert(k);
        const toml::node* n = t_ ? t_->get(k) : nullptr;
        if (!n) return 0.0;
        std::optional<double> v;
        if (auto d = n->as_floating_point()) v = d->get();
        else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
        if (!v) throw RecipeError(fmt::format("{} = {}: must be 0 or a number in [{}, {}] {}", field(k), show(*n), lo, hi, unit));
        if (*v != 0.0 && !(std::isfinite(*v) && *v >= lo && *v <= hi))
            throw RecipeError(fmt::format("{} = {}: must be 0 or in [{}, {}] {}", field(k), *v, lo, hi, unit));
        return *v;
    }

    double number(const std::string& k, double lo, double hi, std::optional<double> fallback, const char* unit = "")
    {
        used_.insert(k);
        const toml::node* n = t_ ? t_->get(k) : nullptr;
        if (!n) {
            if (fallback) return *fallback;
            throw RecipeError(fmt::format("{} is missing: required, a number in [{}, {}] {}", field(k), lo, hi, unit));
        }
        std::optional<double> v;
        if (auto d = n->as_floating_point()) v = d->get();
        else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
        if (!v) throw RecipeError(fmt::format("{} = {}: must be a number in [{}, {}] {}", field(k), show(*n), lo, hi, unit));
        if (!std::isfinite(*v) || *v < lo || *v > hi)
            throw RecipeError(fmt::format("{} = {}: must be in [{}, {}] {}", field(k), *v, lo, hi, unit));
        return *v;
    }
    std::uint64_t integer(const std::string& k, std::int64_t lo, std::int64_t hi, std::optional<std::int64_t> fallback)
    {
        used_.insert(k);
        const toml::node* n = t_ ? t_->get(k) : nullptr;
        if (!n) {
            if (fallback) return static_cast<std::uint64_t>(*fallback);
            throw RecipeError(fmt::format("{} is missing: required, an integer in [{}, {}]", field(k), lo, hi));
        }
        auto i = n->as_integer();
        if (!i) throw RecipeError(fmt::format("{} = {}: must be an integer in [{}, {}]", field(k), show(*n), lo, hi));
        if (i->get() < lo || i->get() > hi)
            throw RecipeError(fmt::format("{} = {}: must be an integer in [{}, {}]", field(k), i->get(), lo, hi));
        return static_cast<std::uint64_t>(i->get());
    }
    std::string text(const std::string& k, const std::vector<std::string>& allowed, std::optional<std::string> fallback)
    {
        used_.insert(k);
        const toml::node* n = t_ ? t_->get(k) : nullptr;
        const std::string list = allowed.empty() ? "a string" : "one of " + quotedList(allowed);
        if (!n) {
            if (fallback) return *fallback;
            throw RecipeError(fmt::format("{} is missing: required, {}", field(k), list));
        }
        auto s = n->as_string();
        if (!s) throw RecipeError(fmt::format("{} = {}: must be {}", field(k), show(*n), list));
        if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s->get()) == allowed.end())
            throw RecipeError(fmt::format("{} = {}: must be {}", field(k), quotedText(s->get()), list));
        return s->get();
    }
    bool boolean(const std::string& k, bool fallback)
    {
        used_.insert(k);
        const toml::node* n = t_ ? t_->get(k) : nullptr;
        if (!n) return fallback;
        auto b = n->as_boolean();
        if (!b) throw RecipeError(fmt::format("{} = {}: must be true or false", field(k), show(*n)));
        return b->get();
    }
    Section sub(const std::string& k, bool required)
    {
        used_.insert(k);
        const toml::node* n = t_ ? t_->get(k) : nullptr;
        if (!n) {
            if (required) throw RecipeError(fmt::format("[{}] is missing: required table", field(k)));
            return Section(nullptr, field(k));
        }
        auto t = n->as_table();
        if (!t) throw RecipeError(fmt::format("{} = {}: must be a table", field(k), show(*n)));
        return Section(t, field(k));
    }
    const toml::array* array(const std::string& k)
    {
        used_.insert(k);
        const toml::node* n = t_ ? t_->get(k) : nullptr;
        if (!n) return nullptr;
        auto a = n->as_array();
        if (!a) throw RecipeError(fmt::format("{} = {}: must be an array", field(k), show(*n)));
        return a;
    }
    void finish() const
    {
        if (!t_) return;
        for (const auto& kv : *t_) {
            const std::string k(kv.first.str());
            if (!used_.count(k))
                throw RecipeError(fmt::format("{} = {}: unknown field", field(k), show(kv.second)));
        }
    }
    /// Law parameters: every number in the table, checked later by the law.
    LawParams params(const std::string& k)
    {
        Section s = sub(k, false);
        LawParams q(s.path_);
        if (s.t_)
            for (const auto& kv : *s.t_) {
                const std::string name(kv.first.str());
                std::optional<double> v;
                if (auto d = kv.second.as_floating_point()) v = d->get();
                else if (auto i = kv.second.as_integer()) v = static_cast<double>(i->get());
                if (!v) throw RecipeError(fmt::format("{}.{} = {}: must be a number", s.path_, name, show(kv.second)));
                q.set(name, *v);
            }
        return q;
    }

private:
    const toml::table* t_;
    std::string path_;
    std::set<std::string> used_;
};

} // namespace sinterbed::dem::recipe_detail
