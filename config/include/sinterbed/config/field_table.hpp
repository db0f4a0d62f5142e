#pragma once
// One table of a recipe, declared once: each field's key, where it is stored, its unit, its
// range, its default and its meaning. The declaration reads the table (types, ranges, unknown
// keys, the unit made SI), sets the defaults, checks values set in code, and lists the fields
// for the generated reference, so none of these can disagree with another.

#include "sinterbed/config/field.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sinterbed::config {

/// A value of a file as a message shows it: a string quoted, escaped and cut; a table or an
/// array by its kind; a float in its shortest round trip.
inline std::string shownValue(const toml::node& n)
{
    if (const auto* s = n.as_string()) return quotedText(s->get());
    if (n.is_table()) return "a table";
    if (n.is_array()) return "an array";
    if (const auto* f = n.as_floating_point()) return fmt::format("{}", f->get());
    std::ostringstream o;
    n.visit([&](const auto& x) { o << x; });
    return messageText(o.str());
}

/// One allowed value of a choice field: the word the file writes and what it is stored as.
template <class V>
struct Option {
    const char* name;
    V value;
};

/// The keys a table held, for rules between fields ("velocity_m_s only with drive = velocity").
using GivenKeys = std::set<std::string>;

template <class T>
class FieldTable {
public:
    FieldTable(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

    const std::string& name() const { return name_; }
    const std::string& doc() const { return doc_; }

    /// A number written in `u`, stored in SI; absent: `def` (in `u`).
    FieldTable& number(const char* key, double T::*member, Unit u, Range r, double def, const char* doc)
    {
        Field f = numberField(key, u, r, numberText(def), doc);
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) { v.*member = readNumber(n, u, r, refuse); };
        f.reset = [=](T& v) { v.*member = def * u.toSi; };
        f.value = [=](const T& v) { return std::optional<double>(v.*member / u.toSi); };
        return add(std::move(f));
    }
    /// A number that may be absent (the default is then somebody else's, `absent` says whose).
    FieldTable& number(const char* key, std::optional<double> T::*member, Unit u, Range r, const char* absent,
                       const char* doc)
    {
        Field f = numberField(key, u, r, absent, doc);
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) { v.*member = readNumber(n, u, r, refuse); };
        f.reset = [=](T& v) { v.*member = std::nullopt; };
        f.value = [=](const T& v) { return v.*member ? std::optional<double>(*(v.*member) / u.toSi) : std::nullopt; };
        return add(std::move(f));
    }
    /// A number written in `u` that `set` stores (in SI) where no one member holds it; absent,
    /// nothing is set and `absent` says what applies.
    FieldTable& number(const char* key, std::function<void(T&, double)> set, Unit u, Range r, const char* absent,
                       const char* doc)
    {
        Field f = numberField(key, u, r, absent, doc);
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) { set(v, readNumber(n, u, r, refuse)); };
        f.reset = [](T&) {};
        return add(std::move(f));
    }
    /// An array of numbers written in `u`, each in `r`, stored in SI.
    FieldTable& numbers(const char* key, std::vector<double> T::*member, Unit u, Range r, const char* doc)
    {
        Field f = numberField(key, u, r, "", doc);
        f.doc.allowed = "an array of numbers, each " + f.doc.allowed;
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) {
            const auto* array = n.as_array();
            if (!array) refuse(shownValue(n), "an array of numbers, each " + r.text(u.name));
            std::vector<double> xs;
            for (std::size_t i = 0; i < array->size(); ++i) {
                const Refuse element{[&](const std::string& value, const std::string& allowed) {
                                         refuse.element(i, value, allowed);
                                     },
                                     refuse.element};
                xs.push_back(readNumber(*array->get(i), u, r, element));
            }
            v.*member = std::move(xs);
        };
        f.reset = [=](T& v) { (v.*member).clear(); };
        return add(std::move(f));
    }
    /// The field declared last must be given: absent, it is refused (and documented so).
    FieldTable& required()
    {
        fields_.back().required = true;
        fields_.back().doc.defaultValue = "required";
        return *this;
    }
    /// A whole number in `r` (an integer, or a float with no fraction).
    template <class I>
    FieldTable& whole(const char* key, I T::*member, Range r, I def, const char* doc)
    {
        Field f = numberField(key, unit::none, r, numberText(double(def)), doc);
        f.doc.allowed = "a whole number, " + f.doc.allowed;
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) { v.*member = readWhole<I>(n, r, refuse); };
        f.reset = [=](T& v) { v.*member = def; };
        f.value = [=](const T& v) { return std::optional<double>(double(v.*member)); };
        return add(std::move(f));
    }
    /// A whole number that may be absent (`absent` says what applies then).
    template <class I>
    FieldTable& whole(const char* key, std::optional<I> T::*member, Range r, const char* absent, const char* doc)
    {
        Field f = numberField(key, unit::none, r, absent, doc);
        f.doc.allowed = "a whole number, " + f.doc.allowed;
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) { v.*member = readWhole<I>(n, r, refuse); };
        f.reset = [=](T& v) { v.*member = std::nullopt; };
        f.value = [=](const T& v) { return v.*member ? std::optional<double>(double(*(v.*member))) : std::nullopt; };
        return add(std::move(f));
    }
    /// true or false (a TOML boolean: 1 or "yes" is a typo, not a truth value).
    FieldTable& flag(const char* key, bool T::*member, bool def, const char* doc)
    {
        Field f{{name_, key, "", "`true`, `false`", def ? "true" : "false", doc}, {}, {}, {}};
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) {
            const auto* b = n.as_boolean();
            if (!b) refuse(shownValue(n), "true or false");
            v.*member = b->get();
        };
        f.reset = [=](T& v) { v.*member = def; };
        return add(std::move(f));
    }
    /// A non-empty string checked elsewhere (a file name, a law another stage knows); `allowed`
    /// says what it may be. An empty `def` shows as `absent`.
    /// `valid`, when given, is what else the string must be (`allowed` says it in words).
    FieldTable& text(const char* key, std::string T::*member, std::string def, const char* allowed, const char* doc,
                     const char* absent = "", std::function<bool(const std::string&)> valid = {})
    {
        Field f{{name_, key, "", allowed, def.empty() ? absent : "`" + def + "`", doc}, {}, {}, {}};
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) {
            std::string s = readText(n, refuse);
            if (valid && !valid(s)) refuse(quotedText(s), allowed);
            v.*member = std::move(s);
        };
        f.reset = [=](T& v) { v.*member = def; };
        return add(std::move(f));
    }
    /// One of `options`, stored as its value. A `def` that is no option's value (an empty string:
    /// decided elsewhere) shows as `absent`.
    template <class V>
    FieldTable& choice(const char* key, V T::*member, std::vector<Option<V>> options, V def, const char* doc,
                       const char* absent = "")
    {
        std::string allowed, defaultText = absent, names;
        for (const auto& o : options) {
            allowed += (allowed.empty() ? "`" : ", `") + std::string(o.name) + "`";
            names += (names.empty() ? "\"" : ", \"") + std::string(o.name) + "\"";
            if (o.value == def) defaultText = "`" + std::string(o.name) + "`";
        }
        Field f{{name_, key, "", allowed, defaultText, doc}, {}, {}, {}};
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) {
            const std::string word = readText(n, refuse);
            for (const auto& o : options)
                if (word == o.name) {
                    v.*member = o.value;
                    return;
                }
            refuse(quotedText(word), names);
        };
        f.reset = [=](T& v) { v.*member = def; };
        // A word set in code (a command-line option) is checked too; `def` stands for itself.
        f.word = [=](const T& v) -> std::optional<std::pair<std::string, std::string>> {
            if (v.*member == def) return std::nullopt;
            for (const auto& o : options)
                if (v.*member == o.value) return std::nullopt;
            if constexpr (std::is_same_v<V, std::string>) return std::make_pair(quotedText(v.*member), names);
            else return std::make_pair(std::string("a value no option names"), names);
        };
        return add(std::move(f));
    }

    /// A value of any TOML type that `read` converts (an array of points, a sub-table): it
    /// returns false for a value it cannot take, which is then refused with `allowed`. A
    /// ConfigError `read` throws (a nested table's) goes out as it is.
    FieldTable& parsed(const char* key, std::function<bool(const toml::node&, T&)> read, const char* unitName,
                       const char* allowed, const char* absent, const char* doc)
    {
        Field f{{name_, key, unitName, allowed, absent, doc}, {}, {}, {}};
        f.read = [=](const toml::node& n, T& v, const Refuse& refuse) {
            if (!read(n, v)) refuse(shownValue(n), allowed);
        };
        f.reset = [](T&) {};
        return add(std::move(f));
    }

    /// Every field's default.
    void applyDefaults(T& v) const
    {
        for (const auto& f : fields_) f.reset(v);
    }

    /// Reads the fields `t` holds over `v` (null: no table, nothing changes). A key the table
    /// does not declare, a value of the wrong type or out of its range is a ConfigError naming
    /// `source`, the field, the value and what is allowed. Returns the keys read.
    /// `shownName`, when given, is the table's name in the messages: one entry of an array of
    /// tables ("materials[1]").
    GivenKeys read(const toml::table* t, T& v, const std::string& source, const std::string& shownName = {}) const
    {
        GivenKeys given;
        if (!t) return given;
        const std::string& table = shownName.empty() ? name_ : shownName;
        for (const auto& [k, node] : *t) {
            const std::string key(k.str());
            const Field* f = find(key);
            if (!f) refuseUnknown(source, table, key);
            const Refuse refuse{[&](const std::string& value, const std::string& allowed) {
                                    refuseField(source, table, key, value, allowed);
                                },
                                [&](std::size_t i, const std::string& value, const std::string& allowed) {
                                    refuseField(source, table, key + "[" + std::to_string(i) + "]", value, allowed);
                                }};
            f->read(node, v, refuse);
            given.insert(key);
        }
        for (const auto& f : fields_)
            if (f.required && !given.count(f.doc.key)) refuseMissing(source, table, f.doc.key, f.doc.allowed);
        return given;
    }

    /// Checks numbers and choices set in code (from command-line options) against the declared
    /// ranges and options; the message shows a number in the field's own unit.
    void check(const T& v, const std::string& source) const
    {
        for (const auto& f : fields_) {
            if (f.word)
                if (const auto bad = f.word(v)) refuseField(source, name_, f.doc.key, bad->first, bad->second);
            if (!f.value) continue;
            const std::optional<double> x = f.value(v);
            if (x && !(std::isfinite(*x) && f.range.contains(*x)))
                refuseField(source, name_, f.doc.key, numberText(*x), f.doc.allowed);
        }
    }

    std::vector<FieldDoc> docs() const
    {
        std::vector<FieldDoc> d;
        for (const auto& f : fields_) d.push_back(f.doc);
        return d;
    }

    /// An error for `key` in this table's words: for rules between fields.
    [[noreturn]] void refuse(const std::string& source, const std::string& key, const std::string& shownValue,
                             const std::string& allowed) const
    {
        refuseField(source, name_, key, shownValue, allowed);
    }

private:
    // How a reader refuses a value: the field's own, or an element of its array.
    struct Refuse {
        std::function<void(const std::string& value, const std::string& allowed)> field;
        std::function<void(std::size_t i, const std::string& value, const std::string& allowed)> element;
        void operator()(const std::string& value, const std::string& allowed) const { field(value, allowed); }
    };
    struct Field {
        FieldDoc doc;
        std::function<void(const toml::node&, T&, const Refuse&)> read;
        std::function<void(T&)> reset;
        std::function<std::optional<double>(const T&)> value;  // numbers only, in the field's unit
        Range range{0, 0};
        bool required = false;
        // choices only: the value as shown and the allowed words, when it is no option's
        std::function<std::optional<std::pair<std::string, std::string>>(const T&)> word{};
    };

    Field numberField(const char* key, Unit u, Range r, std::string defaultText, const char* doc) const
    {
        Field f{{name_, key, u.name, r.text(u.name), std::move(defaultText), doc}, {}, {}, {}, r};
        return f;
    }

    FieldTable& add(Field f)
    {
        if (f.doc.doc.empty()) throw std::logic_error("recipe field " + name_ + "." + f.doc.key + " has no doc string");
        if (find(f.doc.key)) throw std::logic_error("recipe field " + name_ + "." + f.doc.key + " declared twice");
        fields_.push_back(std::move(f));
        return *this;
    }

    const Field* find(const std::string& key) const
    {
        for (const auto& f : fields_)
            if (f.doc.key == key) return &f;
        return nullptr;
    }

    [[noreturn]] void refuseUnknown(const std::string& source, const std::string& table, const std::string& key) const
    {
        std::string keys;
        for (const auto& f : fields_) keys += (keys.empty() ? "" : ", ") + f.doc.key;
        throw ConfigError((source.empty() ? "" : source + ": ") + "unknown key " + dotted(table, messageText(key)) +
                          ": allowed " + keys);
    }

    // A number from the file as the file has it (shortest round trip: 2000000, not 2e+06).
    static std::string fileNumber(double x) { return std::isfinite(x) ? fmt::format("{}", x) : numberText(x); }

    static double readNumber(const toml::node& n, Unit u, const Range& r, const Refuse& refuse)
    {
        if (!n.is_number()) refuse(shownValue(n), "a number, " + r.text(u.name));
        const double x = n.value<double>().value();
        if (!(std::isfinite(x) && r.contains(x))) refuse(fileNumber(x), r.text(u.name));
        return x * u.toSi;
    }

    // An integer is taken exactly (a seed above 2^53 keeps its last digits); a float only
    // when it has no fraction.
    template <class I>
    static I readWhole(const toml::node& n, const Range& r, const Refuse& refuse)
    {
        if (const auto* i = n.as_integer()) {
            const std::int64_t x = i->get();
            if (!r.contains(double(x)) || (std::is_unsigned_v<I> && x < 0)) refuse(fileNumber(double(x)), r.text(""));
            return static_cast<I>(x);
        }
        const double x = readNumber(n, unit::none, r, refuse);
        if (x != std::floor(x)) refuse(fileNumber(x), "a whole number, " + r.text(""));
        return static_cast<I>(x);
    }

    static std::string readText(const toml::node& n, const Refuse& refuse)
    {
        const auto* s = n.as_string();
        if (!s || s->get().empty()) refuse(shownValue(n), "a non-empty string");
        return s->get();
    }

    std::string name_;
    std::string doc_;
    std::vector<Field> fields_;
};

}  // namespace sinterbed::config
