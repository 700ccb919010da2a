#include "storage/xyz.hpp"

#include <cmath>
#include <optional>

#include "engine/errors.hpp"
#include "storage/text_io.hpp"

namespace jam::io {

namespace {

using text::LineReader;

// key=value pairs of the comment line; values may be "double quoted".
std::map<std::string, std::string> parse_comment(const std::string& s, const LineReader& in) {
    std::map<std::string, std::string> kv;
    size_t i = 0;
    auto skip_ws = [&] {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    };
    while (true) {
        skip_ws();
        if (i >= s.size()) break;
        const size_t k0 = i;
        while (i < s.size() && s[i] != '=' && s[i] != ' ' && s[i] != '\t') ++i;
        std::string key = s.substr(k0, i - k0);
        std::string value;
        if (i < s.size() && s[i] == '=') {
            ++i;
            if (i < s.size() && s[i] == '"') {
                const size_t close = s.find('"', i + 1);
                if (close == std::string::npos) in.fail("unterminated quote in comment line");
                value = s.substr(i + 1, close - i - 1);
                i = close + 1;
            } else {
                const size_t v0 = i;
                while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
                value = s.substr(v0, i - v0);
            }
        }
        for (char& ch : key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        kv[key] = value;
    }
    return kv;
}

struct Column {
    std::string name;
    char type;
    int count;
    int first;  // index of the first token
};

std::string species_name(int s) {
    if (s == 0) return "S";
    if (s == 1) return "L";
    return std::string("T").append(std::to_string(s));  // not "T" + ...: GCC 12 -Wrestrict
}

std::optional<int> known_species(const std::string& name) {
    if (name == "S") return 0;
    if (name == "L") return 1;
    const size_t skip = (name.size() > 1 && name[0] == 'T') ? 1 : 0;
    if (name.size() <= skip) return std::nullopt;
    for (size_t k = skip; k < name.size(); ++k)
        if (!std::isdigit(static_cast<unsigned char>(name[k]))) return std::nullopt;
    if (name.size() - skip > 6) return std::nullopt;
    return std::stoi(name.substr(skip));
}

}  // namespace

Configuration read_xyz(const std::string& path, const XyzReadOptions& options) {
    LineReader in(path);
    std::string line;
    if (!in.next(line)) throw InputError(path + ": empty file (not an XYZ file)");
    auto tok = text::split(line);
    if (tok.size() != 1) in.fail("first line must be the particle count");
    const long n = text::parse_long(tok[0], in, "particle count");
    if (n < 1 || n > 100'000'000) in.fail("implausible particle count " + tok[0]);
    if (!in.next(line)) throw InputError(path + ": truncated after the particle count");
    const auto kv = parse_comment(line, in);

    const auto lat = kv.find("lattice");
    if (lat == kv.end()) in.fail("no Lattice=\"...\" (a periodic box is required)");
    const auto lt = text::split(lat->second);
    if (lt.size() != 9) in.fail("Lattice needs 9 numbers (got " + std::to_string(lt.size()) + ")");
    double l[9];
    for (int k = 0; k < 9; ++k) l[k] = text::parse_double(lt[k], in, "lattice component");
    if (l[1] != 0 || l[2] != 0 || l[5] != 0)
        in.fail("Lattice must have a = (L_x, 0, 0) and b = (b_x, L_y, 0) (rotated cells are "
                "not supported)");
    const double lx = l[0], ly = l[4], bx = l[3];
    double gamma = bx / ly;
    auto st = kv.find("box_strain");
    if (st == kv.end()) st = kv.find("strain");  // files written before the strains were named
    if (st != kv.end()) {
        const double g = text::parse_double(st->second, in, "strain");
        if (std::fabs(g * ly - bx) <= 1e-9 * std::max(1.0, std::fabs(bx))) gamma = g;
    }

    std::vector<Column> cols;
    {
        const auto pr = kv.find("properties");
        const std::string props = pr == kv.end() ? "species:S:1:pos:R:3" : pr->second;
        std::vector<std::string> parts;
        size_t a = 0;
        while (a <= props.size()) {
            size_t b = props.find(':', a);
            if (b == std::string::npos) b = props.size();
            parts.push_back(props.substr(a, b - a));
            a = b + 1;
        }
        if (parts.size() % 3 != 0) in.fail("Properties must be name:type:count triples");
        int first = 0;
        for (size_t k = 0; k < parts.size(); k += 3) {
            const char t = parts[k + 1].size() == 1 ? parts[k + 1][0] : '?';
            if (t != 'S' && t != 'R' && t != 'I' && t != 'L')
                in.fail("Properties type of '" + parts[k] + "' must be S, R, I or L");
            const int cnt = static_cast<int>(text::parse_long(parts[k + 2], in, "column count"));
            if (cnt < 1 || cnt > 9) in.fail("bad column count for '" + parts[k] + "'");
            cols.push_back({parts[k], t, cnt, first});
            first += cnt;
        }
    }
    auto find = [&](const char* name) -> const Column* {
        for (const auto& c : cols)
            if (c.name == name) return &c;
        return nullptr;
    };
    const Column* pos = find("pos");
    const Column* spc = find("species");
    const Column* rad = find("radius");
    const Column* dia = find("diameter");
    const Column* img = find("image");
    if (!pos || pos->count < 2 || pos->type != 'R') in.fail("Properties needs pos:R:2 or pos:R:3");
    if (!rad && !dia && options.species_diameters.empty())
        in.fail("no radius or diameter column (and no species -> diameter map given)");
    if ((rad && rad->type != 'R') || (dia && dia->type != 'R') || (img && img->type != 'I'))
        in.fail("radius/diameter must be R columns and image an I column");
    const int ncols = cols.back().first + cols.back().count;

    Configuration c;
    try {
        c.box = Box(lx, ly, gamma);
    } catch (const InputError& e) {
        in.fail(e.what());
    }
    c.positions.resize(2, n);
    c.images = Images::Zero(2, n);
    c.diameters.resize(n);
    c.species = Eigen::VectorXi::Zero(n);
    std::map<std::string, int> other_names;
    for (long j = 0; j < n; ++j) {
        if (!in.next(line))
            throw InputError(path + ": truncated: " + std::to_string(j) + " of " +
                             std::to_string(n) + " particle lines");
        tok = text::split(line, true);
        if (static_cast<int>(tok.size()) != ncols)
            in.fail("particle line has " + std::to_string(tok.size()) + " columns, Properties "
                    "declares " + std::to_string(ncols));
        std::string name = spc ? tok[static_cast<size_t>(spc->first)] : "S";
        if (const auto s = known_species(name)) {
            c.species[j] = *s;
        } else {
            const auto it = other_names.emplace(name, static_cast<int>(other_names.size())).first;
            c.species[j] = it->second;
        }
        c.positions(0, j) = text::parse_double(tok[static_cast<size_t>(pos->first)], in, "x");
        c.positions(1, j) = text::parse_double(tok[static_cast<size_t>(pos->first + 1)], in, "y");
        if (rad) {
            c.diameters[j] = 2 * text::parse_double(tok[static_cast<size_t>(rad->first)], in,
                                                    "radius");
        } else if (dia) {
            c.diameters[j] = text::parse_double(tok[static_cast<size_t>(dia->first)], in,
                                                "diameter");
        } else {
            const auto it = options.species_diameters.find(name);
            if (it == options.species_diameters.end())
                in.fail("no diameter given for species '" + name + "'");
            c.diameters[j] = it->second;
        }
        if (!(c.diameters[j] > 0)) in.fail("diameter must be positive");
        if (img && img->count >= 2) {
            c.images(0, j) = static_cast<int>(
                text::parse_long(tok[static_cast<size_t>(img->first)], in, "image"));
            c.images(1, j) = static_cast<int>(
                text::parse_long(tok[static_cast<size_t>(img->first + 1)], in, "image"));
        }
    }
    c.wrap();
    throw_if_problems(c.problems(), path);
    return c;
}

void write_xyz(const std::string& path, const Configuration& c, bool overwrite) {
    throw_if_problems(c.problems(), path + ": cannot export");
    using text::fmt17;
    text::TextOut out(path, overwrite);
    const Box& b = c.box;
    out.printf("%d\n", c.size());
    out.printf("Lattice=\"%s 0 0 %s %s 0 0 0 1\" Properties=species:S:1:pos:R:3:radius:R:1:"
               "image:I:2 box_strain=%s pbc=\"T T F\"\n",
               fmt17(b.lx()).c_str(), fmt17(b.strain() * b.ly()).c_str(), fmt17(b.ly()).c_str(),
               fmt17(b.strain()).c_str());
    for (int j = 0; j < c.size(); ++j)
        out.printf("%s %s %s 0 %s %d %d\n", species_name(c.species[j]).c_str(),
                   fmt17(c.positions(0, j)).c_str(), fmt17(c.positions(1, j)).c_str(),
                   fmt17(0.5 * c.diameters[j]).c_str(), c.images(0, j), c.images(1, j));
    out.close();
}

}  // namespace jam::io
