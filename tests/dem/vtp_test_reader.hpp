// A reader of the binary VTK XML files the DEM writes, written from the VTK
// file-format description rather than from the writer: the XML head's
// attributes, and each appended array found at its offset past the '_' marker
// as a UInt64 byte count followed by that many raw little-endian bytes.
#pragma once
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sinterbed::dem::testing {

inline std::string readWholeFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The attributes of an XML start tag (the text between '<' and '>').
inline std::map<std::string, std::string> tagAttributes(const std::string& tag)
{
    std::map<std::string, std::string> out;
    std::size_t at = 0;
    while ((at = tag.find("=\"", at)) != std::string::npos) {
        std::size_t keyStart = tag.rfind(' ', at);
        const std::string key = tag.substr(keyStart + 1, at - keyStart - 1);
        const std::size_t end = tag.find('"', at + 2);
        out[key] = tag.substr(at + 2, end - at - 2);
        at = end + 1;
    }
    return out;
}

/// Every start tag named NAME in TEXT (up to LIMIT), as attribute maps.
inline std::vector<std::map<std::string, std::string>> tags(const std::string& text, const std::string& name,
                                                            std::size_t limit = std::string::npos)
{
    std::vector<std::map<std::string, std::string>> out;
    const std::string open = "<" + name;
    for (std::size_t at = text.find(open); at != std::string::npos && at < limit; at = text.find(open, at + 1)) {
        const char next = text[at + open.size()];
        if (next != ' ' && next != '>' && next != '/') continue;
        out.push_back(tagAttributes(text.substr(at + 1, text.find('>', at) - at - 1)));
    }
    return out;
}

struct VtpArray {
    std::string name, type;
    int components = 1;
    std::vector<double> values; ///< every type read as double
};

struct VtpFile {
    std::map<std::string, std::string> file, piece, appended;
    std::vector<VtpArray> pointData;
    VtpArray points, connectivity, offsets;
    const VtpArray* find(const std::string& name) const
    {
        for (const VtpArray& a : pointData)
            if (a.name == name) return &a;
        return nullptr;
    }
};

template <class T>
std::vector<double> decode(const std::string& bytes)
{
    if (bytes.size() % sizeof(T)) throw std::runtime_error("array bytes are not a whole number of values");
    std::vector<double> out(bytes.size() / sizeof(T));
    for (std::size_t i = 0; i < out.size(); ++i) {
        T v;
        std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
        out[i] = static_cast<double>(v);
    }
    return out;
}

inline VtpFile readVtp(const std::string& path)
{
    const std::string s = readWholeFile(path);
    VtpFile f;
    const std::size_t appendedAt = s.find("<AppendedData");
    if (appendedAt == std::string::npos) throw std::runtime_error(path + ": no AppendedData");
    const std::size_t base = s.find('_', appendedAt) + 1; // the offsets count from the byte after '_'
    f.file = tags(s, "VTKFile", appendedAt).at(0);
    f.piece = tags(s, "Piece", appendedAt).at(0);
    f.appended = tags(s, "AppendedData").at(0);
    auto read = [&](const std::map<std::string, std::string>& a) {
        VtpArray out;
        out.name = a.count("Name") ? a.at("Name") : "";
        out.type = a.at("type");
        out.components = a.count("NumberOfComponents") ? std::stoi(a.at("NumberOfComponents")) : 1;
        if (a.at("format") != "appended") throw std::runtime_error(path + ": array " + out.name + " is not appended");
        const std::size_t at = base + std::stoull(a.at("offset"));
        std::uint64_t bytes = 0;
        if (at + sizeof bytes > s.size()) throw std::runtime_error(path + ": offset past the end");
        std::memcpy(&bytes, s.data() + at, sizeof bytes);
        if (at + sizeof bytes + bytes > s.size()) throw std::runtime_error(path + ": array past the end");
        const std::string raw = s.substr(at + sizeof bytes, bytes);
        if (out.type == "Float64") out.values = decode<double>(raw);
        else if (out.type == "Float32") out.values = decode<float>(raw);
        else if (out.type == "Int64") out.values = decode<std::int64_t>(raw);
        else if (out.type == "Int32") out.values = decode<std::int32_t>(raw);
        else if (out.type == "UInt32") out.values = decode<std::uint32_t>(raw);
        else if (out.type == "UInt16") out.values = decode<std::uint16_t>(raw);
        else throw std::runtime_error(path + ": unexpected type " + out.type);
        return out;
    };
    // The sections in the head: PointData, Points, Verts, each with its DataArrays.
    auto section = [&](const std::string& name) {
        const std::size_t from = s.find("<" + name + ">") != std::string::npos ? s.find("<" + name + ">")
                                                                                : s.find("<" + name + " ");
        const std::size_t to = s.find("</" + name + ">");
        if (from == std::string::npos || to == std::string::npos || to > appendedAt)
            throw std::runtime_error(path + ": no " + name + " section");
        std::vector<VtpArray> out;
        for (const auto& a : tags(s.substr(from, to - from), "DataArray")) out.push_back(read(a));
        return out;
    };
    f.pointData = section("PointData");
    f.points = section("Points").at(0);
    // the cells: vertices (particle files) or triangles (granule surfaces)
    const bool polys = s.find("<Polys>") != std::string::npos && s.find("<Polys>") < appendedAt;
    for (VtpArray& a : section(polys ? "Polys" : "Verts")) (a.name == "connectivity" ? f.connectivity : f.offsets) = a;
    return f;
}

} // namespace sinterbed::dem::testing
