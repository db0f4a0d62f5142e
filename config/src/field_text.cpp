// The words the field tables' messages and the generated reference are made of.
#include "sinterbed/config/field.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sinterbed::config {

bool Range::contains(double v) const
{
    if (zeroToo && v == 0.0) return true;
    const bool aboveLo = loOpen ? v > lo : v >= lo;
    const bool belowHi = hiOpen ? v < hi : v <= hi;
    return aboveLo && belowHi;
}

std::string Range::text(const char* unit) const
{
    const std::string u = (unit && *unit) ? std::string(" ") + unit : std::string();
    // An infinite end is never reached: open whatever the flag says.
    const bool openHi = hiOpen || std::isinf(hi);
    const std::string interval =
        fmt::format("{}{}, {}{}", loOpen ? "(" : "[", numberText(lo), numberText(hi), openHi ? ")" : "]");
    return (zeroToo ? "0 or " : "") + interval + u;
}

std::string dotted(const std::string& table, const std::string& key) { return table.empty() ? key : table + "." + key; }

std::string numberText(double v)
{
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{:g}", v);
}

std::string quotedText(const std::string& v) { return "\"" + messageText(v) + "\""; }

void refuseField(const std::string& source, const std::string& table, const std::string& key,
                 const std::string& shownValue, const std::string& allowed)
{
    throw ConfigError(fmt::format("{}{} = {}: allowed {}", source.empty() ? "" : source + ": ",
                                  dotted(table, messageText(key)), shownValue, allowed));
}

void refuseMissing(const std::string& source, const std::string& table, const std::string& key,
                   const std::string& allowed)
{
    throw ConfigError(fmt::format("{}{} is missing: allowed {}", source.empty() ? "" : source + ": ",
                                  dotted(table, key), allowed));
}

namespace {

// A table cell may not hold a bare '|' (it would start a new column).
std::string cell(const std::string& text)
{
    std::string out;
    for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

}  // namespace

std::string markdownTable(const std::string& heading, const std::vector<FieldDoc>& fields)
{
    std::string out = fmt::format("\n### {}\n\n| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n",
                                  heading);
    for (const auto& f : fields)
        out += fmt::format("| `{}` | {} | {} | {} | {} |\n", dotted(f.table, f.key), cell(f.unit),
                           cell(f.defaultValue), cell(f.allowed), cell(f.doc));
    return out;
}

std::string markdownReference(const std::vector<std::vector<FieldDoc>>& tables)
{
    std::string out;
    for (const auto& fields : tables)
        if (!fields.empty()) out += markdownTable("[" + fields.front().table + "]", fields);
    return out;
}

}  // namespace sinterbed::config
