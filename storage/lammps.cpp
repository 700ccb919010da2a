#include "storage/lammps.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "engine/errors.hpp"
#include "storage/text_io.hpp"

namespace jam::io {

namespace {

using text::LineReader;

bool is_section(const std::vector<std::string>& tok) {
    return !tok.empty() && std::isalpha(static_cast<unsigned char>(tok[0][0]));
}

bool ends_with(const std::vector<std::string>& tok, std::initializer_list<const char*> words) {
    if (tok.size() < words.size()) return false;
    size_t k = tok.size() - words.size();
    for (const char* w : words)
        if (tok[k++] != w) return false;
    return true;
}

// Header keywords jamscope does not need but real data files carry ("0 bonds", ...).
bool ignorable_header(const std::vector<std::string>& tok) {
    static const char* counts[] = {"bonds",     "angles", "dihedrals", "impropers", "ellipsoids",
                                   "lines",     "triangles", "bodies"};
    if (tok.size() == 2)
        for (const char* c : counts)
            if (tok[1] == c) return true;
    if (tok.size() == 3 && tok[2] == "types") return true;  // "2 bond types" ...
    if (tok.size() >= 2 && tok[1] == "extra") return true;   // "4 extra bond per atom" ...
    return false;
}

// "box_strain=" (and "strain=" of files written before the two strains were named apart).
std::optional<double> title_strain(const std::string& title) {
    const auto at = title.find("strain=");
    if (at == std::string::npos) return std::nullopt;
    const std::string rest = title.substr(at + 7);
    char* end = nullptr;
    const double v = std::strtod(rest.c_str(), &end);
    if (end == rest.c_str() || !std::isfinite(v)) return std::nullopt;
    return v;
}

struct Atom {
    bool seen = false;
    int type = 0;
    double diameter = 0, x = 0, y = 0;
    int ix = 0, iy = 0;
};

// c (its box set) with the atoms, in id order: positions from the cell's lower corner, image
// flags, diameters, species = type - 1; wrapped and validated.
Configuration with_atoms(Configuration c, const std::vector<Atom>& atoms, const std::string& path) {
    const auto n = static_cast<Eigen::Index>(atoms.size());
    c.positions.resize(2, n);
    c.images = Images::Zero(2, n);
    c.diameters.resize(n);
    c.species.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const Atom& a = atoms[static_cast<size_t>(j)];
        c.positions(0, j) = a.x;
        c.positions(1, j) = a.y;
        c.images(0, j) = a.ix;
        c.images(1, j) = a.iy;
        c.diameters[j] = a.diameter;
        c.species[j] = a.type - 1;
    }
    c.wrap();
    throw_if_problems(c.problems(), path);
    return c;
}

}  // namespace

Configuration read_lammps_data(const std::string& path, const LammpsReadOptions& options) {
    LineReader in(path);
    std::string line;
    if (!in.next(line)) throw InputError(path + ": empty file (not a LAMMPS data file)");
    const std::optional<double> strain = title_strain(line);
    long n_atoms = -1, n_types = -1;
    std::optional<std::pair<double, double>> xb, yb;
    double xy = 0;
    std::vector<Atom> atoms;
    bool have_atoms = false;
    std::vector<std::string> tok;

    // Header: until the first section keyword.
    bool in_header = true;
    while (in_header && in.next(line)) {
        tok = text::split(line);
        if (tok.empty()) continue;
        if (is_section(tok)) {
            in_header = false;
            break;
        }
        if (tok.size() == 2 && tok[1] == "atoms") {
            n_atoms = text::parse_long(tok[0], in, "atom count");
        } else if (tok.size() == 3 && tok[1] == "atom" && tok[2] == "types") {
            n_types = text::parse_long(tok[0], in, "atom type count");
        } else if (tok.size() == 4 && ends_with(tok, {"xlo", "xhi"})) {
            xb = {text::parse_double(tok[0], in, "xlo"), text::parse_double(tok[1], in, "xhi")};
        } else if (tok.size() == 4 && ends_with(tok, {"ylo", "yhi"})) {
            yb = {text::parse_double(tok[0], in, "ylo"), text::parse_double(tok[1], in, "yhi")};
        } else if (tok.size() == 4 && ends_with(tok, {"zlo", "zhi"})) {
            text::parse_double(tok[0], in, "zlo");  // 2D: checked for sanity, then ignored
            text::parse_double(tok[1], in, "zhi");
        } else if (tok.size() == 6 && ends_with(tok, {"xy", "xz", "yz"})) {
            xy = text::parse_double(tok[0], in, "xy tilt");
        } else if (!ignorable_header(tok)) {
            in.fail("unrecognized header line '" + line + "'");
        }
    }
    if (n_atoms < 0) throw InputError(path + ": header has no 'N atoms' line");
    if (n_atoms < 1) throw InputError(path + ": the file declares no atoms");
    if (n_atoms > 100'000'000) in.fail("atom count " + std::to_string(n_atoms) + " is implausible");
    if (!xb || !yb) throw InputError(path + ": header lacks 'xlo xhi' or 'ylo yhi'");
    atoms.resize(static_cast<size_t>(n_atoms));

    // Sections. `tok` holds the current section header line.
    while (!in_header && !tok.empty()) {
        const std::string section = tok[0];
        std::vector<std::string> next;
        if (section == "Atoms") {
            if (have_atoms) in.fail("second Atoms section");
            have_atoms = true;
            LammpsStyle style = options.style;
            const auto full = text::split(line, true);
            if (style == LammpsStyle::Auto && full.size() >= 3 && full[1] == "#") {
                if (full[2] == "sphere") style = LammpsStyle::Sphere;
                else if (full[2] == "atomic") style = LammpsStyle::Atomic;
                else in.fail("unsupported atom style '" + full[2] + "' (atomic or sphere)");
            }
            long read = 0;
            while (in.next(line)) {
                tok = text::split(line);
                if (tok.empty()) continue;
                if (is_section(tok)) {
                    next = tok;
                    break;
                }
                LammpsStyle s = style;
                if (s == LammpsStyle::Auto) {
                    if (tok.size() == 5 || tok.size() == 8) s = LammpsStyle::Atomic;
                    else if (tok.size() == 7 || tok.size() == 10) s = LammpsStyle::Sphere;
                }
                const size_t base = s == LammpsStyle::Sphere ? 7 : 5;
                if (s == LammpsStyle::Auto || (tok.size() != base && tok.size() != base + 3))
                    in.fail("Atoms line has " + std::to_string(tok.size()) + " columns (atomic: " +
                            "id type x y z [ix iy iz]; sphere: id type diameter density x y z " +
                            "[ix iy iz])");
                const long id = text::parse_long(tok[0], in, "atom id");
                if (id < 1 || id > n_atoms)
                    in.fail("atom id " + tok[0] + " outside 1.." + std::to_string(n_atoms));
                Atom& a = atoms[static_cast<size_t>(id - 1)];
                if (a.seen) in.fail("duplicate atom id " + tok[0]);
                a.seen = true;
                const long type = text::parse_long(tok[1], in, "atom type");
                if (type < 1 || (n_types > 0 && type > n_types))
                    in.fail("atom type " + tok[1] + " outside 1.." + std::to_string(n_types));
                a.type = static_cast<int>(type);
                const size_t px = s == LammpsStyle::Sphere ? 4 : 2;
                if (s == LammpsStyle::Sphere) a.diameter = text::parse_double(tok[2], in, "diameter");
                a.x = text::parse_double(tok[px], in, "x") - xb->first;
                a.y = text::parse_double(tok[px + 1], in, "y") - yb->first;
                text::parse_double(tok[px + 2], in, "z");
                if (tok.size() == base + 3) {
                    a.ix = static_cast<int>(text::parse_long(tok[base], in, "image flag"));
                    a.iy = static_cast<int>(text::parse_long(tok[base + 1], in, "image flag"));
                }
                if (!options.type_diameters.empty()) {
                    const auto it = options.type_diameters.find(a.type);
                    if (it == options.type_diameters.end())
                        in.fail("no diameter given for atom type " + tok[1]);
                    a.diameter = it->second;
                } else if (s == LammpsStyle::Atomic) {
                    in.fail("atomic style has no diameter column: give a type -> diameter map");
                }
                if (!(a.diameter > 0))
                    in.fail("diameter must be positive (got " + text::fmt17(a.diameter) + ")");
                ++read;
            }
            if (read != n_atoms)
                throw InputError(path + ": Atoms section has " + std::to_string(read) +
                                 " lines, header declares " + std::to_string(n_atoms) +
                                 " atoms (truncated file?)");
        } else {
            // A section jamscope does not use (Masses, Velocities, Bonds, ...): skip its lines.
            while (in.next(line)) {
                tok = text::split(line);
                if (is_section(tok)) {
                    next = tok;
                    break;
                }
            }
        }
        tok = next;
    }
    if (!have_atoms) throw InputError(path + ": no Atoms section");

    Configuration c;
    const double lx = xb->second - xb->first, ly = yb->second - yb->first;
    double gamma = xy / ly;
    try {
        if (strain) {
            // Prefer the exact accumulated strain when it reproduces the tilt.
            const Box b(lx, ly, *strain);
            if (std::fabs(b.shift() - xy) <= 1e-9 * lx) gamma = *strain;
        }
        c.box = Box(lx, ly, gamma);
    } catch (const InputError& e) {
        throw InputError(path + ": " + e.what());
    }
    return with_atoms(c, atoms, path);
}

namespace {

// One frame of a dump: the box and the atoms in file order.
struct DumpFrame {
    double lx = 0, ly = 0, xy = 0, xlo = 0, ylo = 0;
    std::vector<Atom> atoms;
};

// Reads the frame whose "ITEM: TIMESTEP" line was just read. Returns the line after it (the next
// ITEM line, or "" at the end).
std::string read_dump_frame(LineReader& in, DumpFrame& f) {
    std::string line;
    auto need = [&](const char* what) {
        if (!in.next(line)) in.fail(std::string("file ends before ") + what);
        return text::split(line);
    };
    auto tok = need("the timestep value");
    text::parse_long(tok.at(0), in, "timestep");
    tok = need("ITEM: NUMBER OF ATOMS");
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) != 0) in.fail("expected ITEM: NUMBER OF ATOMS");
    tok = need("the number of atoms");
    const long n = text::parse_long(tok.at(0), in, "number of atoms");
    if (n < 2 || n > 100'000'000) in.fail("number of atoms " + tok[0] + " outside 2..1e8");
    tok = need("ITEM: BOX BOUNDS");
    if (line.rfind("ITEM: BOX BOUNDS", 0) != 0) in.fail("expected ITEM: BOX BOUNDS");
    const bool triclinic = line.find("xy") != std::string::npos;
    double lo[3], hi[3], tilt[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
        tok = need("the box bounds");
        if (tok.size() < (triclinic ? 3u : 2u))
            in.fail(std::string("box bounds line needs ") + (triclinic ? "3" : "2") + " numbers");
        lo[d] = text::parse_double(tok[0], in, "box bound");
        hi[d] = text::parse_double(tok[1], in, "box bound");
        if (triclinic) tilt[d] = text::parse_double(tok[2], in, "tilt factor");
    }
    // Triclinic bounds enclose the tilted cell: xlo_bound = xlo + min(0, xy, xz, xy + xz), ...
    const double xy = tilt[0], xz = tilt[1];
    f.xlo = lo[0] - std::min({0.0, xy, xz, xy + xz});
    const double xhi = hi[0] - std::max({0.0, xy, xz, xy + xz});
    f.ylo = lo[1] - std::min(0.0, tilt[2]);
    const double yhi = hi[1] - std::max(0.0, tilt[2]);
    f.lx = xhi - f.xlo;
    f.ly = yhi - f.ylo;
    f.xy = xy;
    if (!(f.lx > 0 && f.ly > 0)) in.fail("box bounds give a non-positive box length");
    tok = need("ITEM: ATOMS");
    if (line.rfind("ITEM: ATOMS", 0) != 0) in.fail("expected ITEM: ATOMS");
    tok = text::split(line.substr(std::string("ITEM: ATOMS").size()));
    auto col = [&](std::initializer_list<const char*> names) -> long {
        for (const char* nm : names)
            for (size_t k = 0; k < tok.size(); ++k)
                if (tok[k] == nm) return static_cast<long>(k);
        return -1;
    };
    const long c_id = col({"id"}), c_type = col({"type"}), c_x = col({"x", "xu"}),
               c_y = col({"y", "yu"}), c_d = col({"diameter"}), c_r = col({"radius"}),
               c_ix = col({"ix"}), c_iy = col({"iy"});
    if (c_id < 0 || c_type < 0 || c_x < 0 || c_y < 0 || (c_d < 0 && c_r < 0))
        in.fail("ITEM: ATOMS needs the columns id, type, x, y and diameter (or radius)");
    const size_t ncol = tok.size();
    f.atoms.assign(static_cast<size_t>(n), Atom{});
    for (long k = 0; k < n; ++k) {
        const auto t = need("all atoms of the frame (truncated file?)");
        if (t.size() != ncol)
            in.fail("atom line has " + std::to_string(t.size()) + " columns, ITEM: ATOMS names " +
                    std::to_string(ncol));
        const long id = text::parse_long(t[c_id], in, "atom id");
        if (id < 1 || id > n) in.fail("atom id " + t[c_id] + " outside 1.." + std::to_string(n));
        Atom& a = f.atoms[static_cast<size_t>(id - 1)];
        if (a.seen) in.fail("duplicate atom id " + t[c_id]);
        a.seen = true;
        const long type = text::parse_long(t[c_type], in, "atom type");
        if (type < 1 || type > 1000) in.fail("atom type " + t[c_type] + " outside 1..1000");
        a.type = static_cast<int>(type);
        a.x = text::parse_double(t[c_x], in, "x") - f.xlo;
        a.y = text::parse_double(t[c_y], in, "y") - f.ylo;
        a.diameter = c_d >= 0 ? text::parse_double(t[c_d], in, "diameter")
                              : 2 * text::parse_double(t[c_r], in, "radius");
        if (!(a.diameter > 0))
            in.fail("diameter must be positive (got " + text::fmt17(a.diameter) + ")");
        if (c_ix >= 0) a.ix = static_cast<int>(text::parse_long(t[c_ix], in, "image flag"));
        if (c_iy >= 0) a.iy = static_cast<int>(text::parse_long(t[c_iy], in, "image flag"));
    }
    while (in.next(line))
        if (!text::split(line).empty()) return line;
    return "";
}

}  // namespace

Configuration read_lammps_dump(const std::string& path, long frame, long* frames) {
    LineReader in(path);
    std::string line;
    while (in.next(line) && text::split(line).empty()) {
    }
    if (line.rfind("ITEM: TIMESTEP", 0) != 0)
        throw InputError(path + ": not a LAMMPS dump (it does not start with ITEM: TIMESTEP)");
    DumpFrame chosen, f;
    long count = 0;
    while (true) {
        const std::string next = read_dump_frame(in, f);
        if (frame < 0 || count == frame) chosen = f;
        ++count;
        if (next.empty()) break;
        if (next.rfind("ITEM: TIMESTEP", 0) != 0)
            in.fail("expected ITEM: TIMESTEP (the next frame), got '" + next.substr(0, 40) + "'");
        if (frame >= 0 && count > frame) break;  // the frame asked for is read
    }
    if (frames) *frames = count;
    if (frame >= count)
        throw InputError(path + ": frame " + std::to_string(frame) + " does not exist (the dump has " +
                         std::to_string(count) + " frames)");
    Configuration c;
    try {
        c.box = Box(chosen.lx, chosen.ly, chosen.xy / chosen.ly);
    } catch (const InputError& e) {
        throw InputError(path + ": " + e.what());
    }
    return with_atoms(c, chosen.atoms, path);
}

namespace {

void check_exportable(const Configuration& c, const std::string& path) {
    throw_if_problems(c.problems(), path + ": cannot export");
    if (c.species.size() > 0 && c.species.minCoeff() < 0)
        throw InputError(path + ": cannot export negative species labels as LAMMPS types");
}

}  // namespace

void write_lammps_data(const std::string& path, const Configuration& c, bool overwrite) {
    check_exportable(c, path);
    using text::fmt17;
    text::TextOut out(path, overwrite);
    const Box& b = c.box;
    out.printf("LAMMPS data file written by jamscope %s box_strain=%s\n\n", JAM_VERSION,
               fmt17(b.strain()).c_str());
    out.printf("%d atoms\n%d atom types\n\n", c.size(), c.species.maxCoeff() + 1);
    out.printf("0 %s xlo xhi\n0 %s ylo yhi\n-0.5 0.5 zlo zhi\n%s 0 0 xy xz yz\n\n",
               fmt17(b.lx()).c_str(), fmt17(b.ly()).c_str(), fmt17(b.shift()).c_str());
    out.put("Atoms # sphere\n\n");
    for (int j = 0; j < c.size(); ++j)
        out.printf("%d %d %s 1 %s %s 0 %d %d 0\n", j + 1, c.species[j] + 1,
                   fmt17(c.diameters[j]).c_str(), fmt17(c.positions(0, j)).c_str(),
                   fmt17(c.positions(1, j)).c_str(), c.images(0, j), c.images(1, j));
    out.close();
}

struct LammpsDumpWriter::Files {
    std::unique_ptr<text::TextOut> atoms, local;
};

LammpsDumpWriter::LammpsDumpWriter(const std::string& path, const std::string& contacts_path,
                                   bool overwrite)
    : files_(std::make_unique<Files>()) {
    JAM_ASSERT(!path.empty() || !contacts_path.empty(), "LammpsDumpWriter needs a file to write");
    if (!path.empty()) files_->atoms = std::make_unique<text::TextOut>(path, overwrite);
    if (!contacts_path.empty())
        files_->local = std::make_unique<text::TextOut>(contacts_path, overwrite);
}

LammpsDumpWriter::~LammpsDumpWriter() = default;

void LammpsDumpWriter::consume(const FramePtr& frame) {
    JAM_ASSERT(frame, "LammpsDumpWriter::consume needs a frame");
    write(*frame);
}

namespace {

void box_bounds(text::TextOut& out, const Box& b) {
    using text::fmt17;
    // The tilt is the whole box strain times L_y, as in extended XYZ's lattice, so a frame
    // read back keeps its box strain (the reduced shift of a data file would give 0.7 back as
    // -0.3); OVITO takes any tilt. Triclinic dump bounds enclose the tilted cell:
    // xlo_bound = xlo + min(0, xy), ...
    const double xy = b.strain() * b.ly();
    out.put("ITEM: BOX BOUNDS xy xz yz pp pp pp\n");
    out.printf("%s %s %s\n", fmt17(std::min(0.0, xy)).c_str(),
               fmt17(b.lx() + std::max(0.0, xy)).c_str(), fmt17(xy).c_str());
    out.printf("0 %s 0\n-0.5 0.5 0\n", fmt17(b.ly()).c_str());
}

}  // namespace

void LammpsDumpWriter::write(const Frame& f) {
    if (!files_->atoms && !files_->local) throw InputError("LAMMPS dump already closed");
    using text::fmt17;
    const Configuration& c = f.config;
    check_exportable(c, (files_->atoms ? files_->atoms : files_->local)->path());
    if (files_->atoms) {
        text::TextOut& out = *files_->atoms;
        out.printf("ITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n%d\n", f.index, c.size());
        box_bounds(out, c.box);
        out.put("ITEM: ATOMS id type x y z radius diameter ix iy\n");
        for (int j = 0; j < c.size(); ++j)
            out.printf("%d %d %s %s 0 %s %s %d %d\n", j + 1, c.species[j] + 1,
                       fmt17(c.positions(0, j)).c_str(), fmt17(c.positions(1, j)).c_str(),
                       fmt17(0.5 * c.diameters[j]).c_str(), fmt17(c.diameters[j]).c_str(),
                       c.images(0, j), c.images(1, j));
    }
    if (files_->local) {
        text::TextOut& lo = *files_->local;
        lo.printf("ITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ENTRIES\n%zu\n", f.index,
                  f.contacts.size());
        box_bounds(lo, c.box);
        lo.put("ITEM: ENTRIES index i j force overlap\n");
        for (size_t k = 0; k < f.contacts.size(); ++k) {
            const Contact& ct = f.contacts[k];
            lo.printf("%zu %d %d %s %s\n", k + 1, ct.i + 1, ct.j + 1, fmt17(ct.force).c_str(),
                      fmt17(ct.overlap).c_str());
        }
    }
}

void LammpsDumpWriter::finish() {
    auto atoms = std::move(files_->atoms);
    auto local = std::move(files_->local);
    if (atoms) atoms->close();
    if (local) local->close();
}

}  // namespace jam::io
