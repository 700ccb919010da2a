#include "storage/run_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "engine/errors.hpp"
#include "storage/hdf5_handles.hpp"
#include "storage/run_layout.hpp"

namespace jam::io {

struct RunReader::Impl {
    std::string path;
    h5::File file;
    int schema = 0;
    long frames = 0;
    std::vector<std::int64_t> steps;
    std::vector<long> particle_rows;
    std::map<long, long> particle_index;  // observable row -> particle frame index
    int n_particles = 0;
    std::int64_t contact_rows = 0;
    bool rigidity = false;  // the optional rigidity series are present
    std::vector<std::string> absent;  // scalars the file predates (layout::absent_scalars)
    bool has(const std::string& scalar) const {
        return std::find(absent.begin(), absent.end(), scalar) == absent.end();
    }

    std::string obs_path(const std::string& name, const char* leaf) const {
        return std::string(layout::kObservables) + "/" + name + "/" + leaf;
    }
    h5::Dataset open(const std::string& rel) const { return h5::open_dataset(file.get(), rel, path); }
    hsize_t rows(const std::string& rel) const {
        h5::Dataset d = open(rel);
        const auto s = h5::shape(d.get(), path);
        if (s.empty()) throw InputError(path + ": dataset /" + rel + " is a scalar, not a series");
        return s[0];
    }
    void load();
    void fill_observables(long row, Frame& f) const;
};

void RunReader::Impl::load() {
    const std::string& p = path;
    const hid_t root = file.get();
    if (!h5::has_attr(root, "schema_version"))
        throw InputError(p + ": not a jamscope run file (no schema_version attribute on /)");
    const auto v = h5::read_attr_ints(root, "schema_version", p);
    schema = v.empty() ? -1 : v[0];
    if (v.size() != 1 || schema != kRunSchemaVersion)
        throw InputError(p + ": unsupported run-file schema version " + std::to_string(schema) +
                         " (this jamscope reads version " + std::to_string(kRunSchemaVersion) +
                         "; a newer jamscope may read it)");
    if (!h5::exists(root, "h5md")) throw InputError(p + ": missing group /h5md (not H5MD)");

    // Visible rows: the commit counter, capped by every observable dataset's length.
    hsize_t n = rows(obs_path(layout::scalars()[0].name, "step"));
    n = std::min(n, rows(obs_path(layout::scalars()[0].name, "time")));
    absent = layout::absent_scalars(root);
    for (const auto& s : layout::scalars())
        if (has(s.name)) n = std::min(n, rows(obs_path(s.name, "value")));
    for (const char* s : {layout::kStress, layout::kStopReason, layout::kProtocol})
        n = std::min(n, rows(obs_path(s, "value")));
    for (const auto& s : layout::rigidity_scalars())
        if (h5::exists(root, obs_path(s.name, "value"))) {
            n = std::min(n, rows(obs_path(s.name, "value")));
            rigidity = true;
        }
    if (h5::has_attr(root, layout::kCommitted)) {
        const auto c = h5::read_attr_ints(root, layout::kCommitted, p);
        if (c.size() == 1 && c[0] >= 0) n = std::min<hsize_t>(n, static_cast<hsize_t>(c[0]));
    }
    frames = static_cast<long>(n);
    {
        h5::Dataset d = open(obs_path(layout::scalars()[0].name, "step"));
        steps = h5::read_rows<std::int64_t>(d.get(), 0, n, p);
    }
    for (size_t k = 1; k < steps.size(); ++k)
        if (steps[k] <= steps[k - 1])
            throw InputError(p + ": corrupt run file: observable steps not increasing at row " +
                             std::to_string(k));

    const std::string disks = layout::kParticles;
    if (!h5::exists(root, disks + "/position")) return;
    hsize_t np = rows(disks + "/position/step");
    for (const char* rel : {"/position/time", "/position/value", "/image/value",
                            "/species/value", "/diameter/value", "/box/edges/value"})
        np = std::min(np, rows(disks + rel));
    const std::string con = layout::kContacts;
    np = std::min({np, rows(con + "/offset"), rows(con + "/count")});
    contact_rows = static_cast<std::int64_t>(
        std::min({rows(con + "/value"), rows(con + "/force"), rows(con + "/overlap"),
                  rows(con + "/rij")}));
    {
        h5::Dataset d = open(disks + "/position/value");
        const auto s = h5::shape(d.get(), p);
        if (s.size() != 3 || s[2] != 2)
            throw InputError(p + ": /" + disks + "/position/value must have shape [F, N, 2]");
        n_particles = static_cast<int>(s[1]);
    }
    h5::Dataset d = open(disks + "/position/step");
    const auto psteps = h5::read_rows<std::int64_t>(d.get(), 0, np, p);
    for (size_t k = 0; k < psteps.size(); ++k) {
        const auto it = std::lower_bound(steps.begin(), steps.end(), psteps[k]);
        if (it == steps.end() || *it != psteps[k]) continue;  // past the last committed row
        const long row = static_cast<long>(it - steps.begin());
        particle_rows.push_back(row);
        particle_index[row] = static_cast<long>(k);
    }
}

RunReader::RunReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
    impl_->path = path;
    impl_->file = h5::open_file(path, false);
    impl_->load();
}

RunReader::~RunReader() = default;
RunReader::RunReader(RunReader&&) noexcept = default;
RunReader& RunReader::operator=(RunReader&&) noexcept = default;

const std::string& RunReader::path() const { return impl_->path; }
int RunReader::schema_version() const { return impl_->schema; }
long RunReader::frame_count() const { return impl_->frames; }
const std::vector<long>& RunReader::particle_rows() const { return impl_->particle_rows; }
bool RunReader::has_particles(long row) const { return impl_->particle_index.count(row) > 0; }
int RunReader::particle_count() const { return impl_->n_particles; }
const std::vector<std::int64_t>& RunReader::steps() const { return impl_->steps; }

void RunReader::Impl::fill_observables(long row, Frame& f) const {
    if (row < 0 || row >= frames)
        throw InputError(path + ": frame row " + std::to_string(row) + " out of range (file has " +
                         std::to_string(frames) + " frames)");
    const auto r = static_cast<hsize_t>(row);
    f.index = static_cast<long>(steps[r]);
    for (const auto& s : layout::scalars()) {
        if (!has(s.name)) {
            if (s.kind == layout::Scalar::F64) s.set(f, std::numeric_limits<double>::quiet_NaN());
            continue;
        }
        h5::Dataset d = open(obs_path(s.name, "value"));
        s.set(f, h5::read_rows<double>(d.get(), r, 1, path)[0]);
    }
    h5::Dataset ds = open(obs_path(layout::kStress, "value"));
    const auto sv = h5::read_rows<double>(ds.get(), r, 1, path);
    if (sv.size() != 4) throw InputError(path + ": /observables/stress/value must be [R, 2, 2]");
    f.obs.stress << sv[0], sv[1], sv[2], sv[3];
    h5::Dataset dr = open(obs_path(layout::kStopReason, "value"));
    f.obs.stop_reason = h5::read_string_rows(dr.get(), r, 1, path)[0];
    h5::Dataset dp = open(obs_path(layout::kProtocol, "value"));
    f.protocol = h5::read_string_rows(dp.get(), r, 1, path)[0];
}

Frame RunReader::read_observables(long row) const {
    h5::quiet();
    Frame f;
    impl_->fill_observables(row, f);
    return f;
}

Frame RunReader::read_frame(long row) const {
    h5::quiet();
    const Impl& m = *impl_;
    const std::string& p = m.path;
    Frame f;
    m.fill_observables(row, f);
    const auto it = m.particle_index.find(row);
    if (it == m.particle_index.end()) {
        std::string near;
        const auto& pr = m.particle_rows;
        const auto up = std::lower_bound(pr.begin(), pr.end(), row);
        // (append, not " " + to_string: GCC 12 raises a false -Wrestrict on the latter)
        if (up != pr.begin()) near.append(" ").append(std::to_string(*(up - 1)));
        if (up != pr.end()) near.append(" ").append(std::to_string(*up));
        throw InputError(p + ": frame row " + std::to_string(row) + " has no particle data" +
                         (near.empty() ? std::string(" (the file has none)")
                                       : " (nearest rows with particles:" + near + ")"));
    }
    const auto k = static_cast<hsize_t>(it->second);
    const std::string disks = std::string(layout::kParticles) + "/";
    const int n = m.n_particles;
    Configuration& c = f.config;
    {
        h5::Dataset d = m.open(disks + "position/value");
        const auto v = h5::read_rows<double>(d.get(), k, 1, p);
        c.positions = Eigen::Map<const Positions>(v.data(), 2, n);
    }
    auto ints = [&](const std::string& rel, long want) {
        h5::Dataset d = m.open(disks + rel);
        auto v = h5::read_rows<int>(d.get(), k, 1, p);
        if (static_cast<long>(v.size()) != want)
            throw InputError(p + ": /" + disks + rel + " has the wrong row size");
        return v;
    };
    const auto img = ints("image/value", 2L * n);
    c.images = Eigen::Map<const Images>(img.data(), 2, n);
    const auto spc = ints("species/value", n);
    c.species = Eigen::Map<const Eigen::VectorXi>(spc.data(), n);
    {
        h5::Dataset d = m.open(disks + "diameter/value");
        const auto v = h5::read_rows<double>(d.get(), k, 1, p);
        if (static_cast<int>(v.size()) != n)
            throw InputError(p + ": /" + disks + "diameter/value has the wrong row size");
        c.diameters = Eigen::Map<const VecX>(v.data(), n);
    }
    double gamma = 0;
    {
        h5::Dataset d = m.open(disks + "position/time");
        gamma = h5::read_rows<double>(d.get(), k, 1, p)[0];
        h5::Dataset de = m.open(disks + "box/edges/value");
        const auto e = h5::read_rows<double>(de.get(), k, 1, p);
        if (e.size() != 4) throw InputError(p + ": box edges must be [F, 2, 2]");
        try {
            c.box = Box(e[0], e[3], gamma);  // strain from time: exact, unlike e[2] / L_y
        } catch (const InputError& err) {
            throw InputError(p + ": frame row " + std::to_string(row) + ": " + err.what());
        }
    }
    const std::string where = p + ": frame row " + std::to_string(row);
    throw_if_problems(c.problems(), where);
    // Contacts of this particle frame: rows [offset, offset + count) of the flat arrays.
    const std::string con = std::string(layout::kContacts) + "/";
    h5::Dataset doff = m.open(con + "offset");
    h5::Dataset dcnt = m.open(con + "count");
    const auto off = h5::read_rows<std::int64_t>(doff.get(), k, 1, p)[0];
    const auto cnt = h5::read_rows<std::int64_t>(dcnt.get(), k, 1, p)[0];
    if (off < 0 || cnt < 0 || off + cnt > m.contact_rows)
        throw InputError(where + ": contact range [" + std::to_string(off) + ", " +
                         std::to_string(off + cnt) + ") outside the contact arrays (" +
                         std::to_string(m.contact_rows) + " rows)");
    const auto o = static_cast<hsize_t>(off), q = static_cast<hsize_t>(cnt);
    h5::Dataset dpair = m.open(con + "value"), dfor = m.open(con + "force"),
                dovl = m.open(con + "overlap"), drij = m.open(con + "rij");
    const auto pairs = h5::read_rows<int>(dpair.get(), o, q, p);
    const auto force = h5::read_rows<double>(dfor.get(), o, q, p);
    const auto overlap = h5::read_rows<double>(dovl.get(), o, q, p);
    const auto rij = h5::read_rows<double>(drij.get(), o, q, p);
    if (pairs.size() != 2 * q || rij.size() != 2 * q)
        throw InputError(where + ": contact pairs and rij must be [M, 2]");
    f.contacts.resize(q);
    for (hsize_t a = 0; a < q; ++a) {
        Contact& ct = f.contacts[a];
        ct.i = pairs[2 * a];
        ct.j = pairs[2 * a + 1];
        if (ct.i < 0 || ct.j < 0 || ct.i >= n || ct.j >= n)
            throw InputError(where + ": contact " + std::to_string(a) + " names particle out of "
                             "range (" + std::to_string(ct.i) + ", " + std::to_string(ct.j) + ")");
        ct.force = force[a];
        ct.overlap = overlap[a];
        ct.rij = Vec2(rij[2 * a], rij[2 * a + 1]);
        if (!std::isfinite(ct.force) || !std::isfinite(ct.overlap) || !ct.rij.allFinite())
            throw InputError(where + ": contact " + std::to_string(a) + " has non-finite values");
    }
    return f;
}

Configuration RunReader::last_configuration() const {
    if (impl_->particle_rows.empty())
        throw InputError(impl_->path + ": the run file holds no particle frames");
    return read_frame(impl_->particle_rows.back()).config;
}

std::vector<std::string> RunReader::observable_names() const {
    std::vector<std::string> out;
    for (const auto& s : layout::scalars())
        if (impl_->has(s.name)) out.emplace_back(s.name);
    if (impl_->rigidity)
        for (const auto& s : layout::rigidity_scalars()) out.emplace_back(s.name);
    return out;
}

std::vector<double> RunReader::series(const std::string& name) const {
    h5::quiet();
    const Impl& m = *impl_;
    std::string rel;
    if (name == "time") {
        rel = m.obs_path(layout::scalars()[0].name, "time");
    } else {
        const auto& t = layout::scalars();
        const auto& rt = layout::rigidity_scalars();
        const bool optional =
            m.rigidity &&
            std::any_of(rt.begin(), rt.end(), [&](const auto& s) { return name == s.name; });
        if (!optional &&
            std::none_of(t.begin(), t.end(), [&](const auto& s) { return name == s.name; }))
            throw InputError(m.path + ": no scalar observable named '" + name + "'" +
                             (!m.rigidity && name.rfind("rigid", 0) == 0
                                  ? " (the rigidity series is written by `dump ... rigidity=on`)"
                                  : ""));
        if (!m.has(name))
            throw InputError(m.path + ": no '" + name +
                             "' series: the file was written by a jamscope that did not record it");
        rel = m.obs_path(name, "value");
    }
    h5::Dataset d = m.open(rel);
    return h5::read_rows<double>(d.get(), 0, static_cast<hsize_t>(m.frames), m.path);
}

std::vector<std::string> RunReader::text_series(const std::string& name) const {
    h5::quiet();
    if (name != layout::kStopReason && name != layout::kProtocol)
        throw InputError(impl_->path + ": no text observable named '" + name + "'");
    h5::Dataset d = impl_->open(impl_->obs_path(name, "value"));
    return h5::read_string_rows(d.get(), 0, static_cast<hsize_t>(impl_->frames), impl_->path);
}

std::vector<Mat2> RunReader::stress_series() const {
    h5::quiet();
    h5::Dataset d = impl_->open(impl_->obs_path(layout::kStress, "value"));
    const auto v = h5::read_rows<double>(d.get(), 0, static_cast<hsize_t>(impl_->frames),
                                         impl_->path);
    std::vector<Mat2> out(static_cast<size_t>(impl_->frames));
    for (size_t r = 0; r < out.size(); ++r)
        out[r] << v[4 * r], v[4 * r + 1], v[4 * r + 2], v[4 * r + 3];
    return out;
}

RunMetadata RunReader::metadata() const {
    h5::quiet();
    const Impl& m = *impl_;
    const std::string& p = m.path;
    RunMetadata meta;
    h5::Group author = h5::open_group(m.file.get(), "h5md/author", p);
    meta.author = h5::read_attr_string(author.get(), "name", p);
    h5::Group g = h5::open_group(m.file.get(), layout::kParameters, p);
    for (const std::string& key : h5::list_members(g.get(), p)) {
        h5::Dataset d = h5::open_dataset(g.get(), key, p);
        h5::Datatype t(H5Dget_type(d.get()));
        const bool is_string = H5Tget_class(t.get()) == H5T_STRING;
        if (key == "seed") {
            meta.seed = h5::read_all<std::uint64_t>(d.get(), p).at(0);
        } else if (key == "program_version") {
            meta.program_version = h5::read_string(g.get(), key, p);
        } else if (key == "script") {
            meta.script = h5::read_string(g.get(), key, p);
        } else if (is_string) {
            meta.texts[key] = h5::read_string(g.get(), key, p);
        } else {
            const auto v = h5::read_all<double>(d.get(), p);
            if (v.size() != 1) throw InputError(p + ": parameter " + key + " is not a scalar");
            meta.numbers[key] = v[0];
        }
    }
    return meta;
}

}  // namespace jam::io
