#include "sinterbed/dem/lammps/lammps_dump.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace sinterbed::dem::lammps {
namespace {

double number(const std::string& s, const std::filesystem::path& path, std::size_t line)
{
    try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
    throw DemError(fmt::format("{}:{}: \"{}\" is not a number", path.string(), line, s));
}

} // namespace

Dump readDump(const std::filesystem::path& path)
{
    std::ifstream in(path);
    if (!in) throw DemError(fmt::format("{}: cannot read the LAMMPS dump", path.string()));
    Dump d;
    std::string text;
    std::size_t line = 0, count = 0;
    bool haveCount = false;
    auto next = [&](std::string& s) {
        ++line;
        return static_cast<bool>(std::getline(in, s));
    };
    while (next(text)) {
        if (text.rfind("ITEM: TIMESTEP", 0) == 0) {
            if (!next(text)) break;
            d.timestep = static_cast<std::uint64_t>(number(text, path, line));
        } else if (text.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
            if (!next(text)) break;
            count = static_cast<std::size_t>(number(text, path, line));
            haveCount = true;
        } else if (text.rfind("ITEM: ATOMS", 0) == 0) {
            if (!haveCount) throw DemError(fmt::format("{}:{}: ATOMS before NUMBER OF ATOMS", path.string(), line));
            std::istringstream h(text.substr(11));
            std::map<std::string, std::size_t> col;
            std::string name;
            for (std::size_t k = 0; h >> name; ++k) col[name] = k;
            const char* need[] = {"id", "radius", "mass", "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz"};
            std::size_t at[12];
            for (int k = 0; k < 12; ++k) {
                auto it = col.find(need[k]);
                if (it == col.end())
                    throw DemError(fmt::format("{}:{}: the dump has no column \"{}\" (needs id radius mass x y z vx vy vz "
                                               "omegax omegay omegaz)",
                                               path.string(), line, need[k]));
                at[k] = it->second;
            }
            d.atoms.reserve(count);
            for (std::size_t i = 0; i < count; ++i) {
                if (!next(text))
                    throw DemError(fmt::format("{}: {} atoms announced, {} found", path.string(), count, i));
                std::istringstream row(text);
                std::vector<std::string> f;
                for (std::string v; row >> v;) f.push_back(v);
                if (f.size() < col.size())
                    throw DemError(fmt::format("{}:{}: {} values, {} columns", path.string(), line, f.size(), col.size()));
                double v[12];
                for (int k = 0; k < 12; ++k) v[k] = number(f[at[k]], path, line);
                DumpAtom a;
                a.id = static_cast<std::uint64_t>(v[0]);
                a.radius = v[1];
                a.mass = v[2];
                a.x = Vec3(v[3], v[4], v[5]);
                a.v = Vec3(v[6], v[7], v[8]);
                a.omega = Vec3(v[9], v[10], v[11]);
                if (!(a.radius > 0) || !(a.mass > 0))
                    throw DemError(fmt::format("{}:{}: radius {:g} and mass {:g} must be positive", path.string(), line,
                                               a.radius, a.mass));
                d.atoms.push_back(a);
            }
            return d;
        }
    }
    throw DemError(fmt::format("{}: no ITEM: ATOMS section (not a finished LAMMPS custom dump)", path.string()));
}

} // namespace sinterbed::dem::lammps
