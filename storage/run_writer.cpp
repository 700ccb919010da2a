#include "storage/run_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <optional>

#include "engine/errors.hpp"
#include "storage/hdf5_handles.hpp"
#include "storage/run_layout.hpp"

namespace jam::io {

namespace {

// Crash safety: a compressed chunk that is rewritten (a partly filled chunk growing by one row)
// changes size and moves, and HDF5 may reuse its old space before the next flush, damaging the
// state the file had at that flush. So only the particle arrays, whose chunks hold exactly one
// frame and are written once, are compressed; the small per-frame series and the contact
// arrays are uncompressed and every write lands in place.
constexpr int kInPlace = 0;

std::string key_problem(const std::string& key) {
    if (key.empty()) return "a parameter name is empty";
    if (key.find('/') != std::string::npos || key == "." || key == "..")
        return "parameter name '" + key + "' must not contain '/' or be '.'";
    if (key == "seed" || key == "program_version" || key == "script")
        return "parameter name '" + key + "' is reserved";
    return {};
}

}  // namespace

std::vector<std::string> RunWriterOptions::problems() const {
    std::vector<std::string> out = schedule.problems();
    if (deflate < 0 || deflate > 9)
        out.push_back("deflate level must be 0-9 (got " + std::to_string(deflate) + ")");
    if (chunk_rows < 1) out.push_back("chunk_rows must be at least 1");
    if (contact_chunk < 1) out.push_back("contact_chunk must be at least 1");
    return out;
}

struct RunWriter::Impl {
    std::string path;
    RunWriterOptions opt;
    h5::File file;
    h5::Dataset obs_step, obs_time, stress, stop_reason, protocol;
    std::vector<h5::Dataset> scalar;  // layout::scalars() order
    std::vector<h5::Dataset> rigidity;  // layout::rigidity_scalars() order, if written
    bool have_particles = false;
    long n_particles = 0;
    h5::Dataset p_step, p_time, edges, position, image, species, diameter;
    h5::Dataset c_offset, c_count, c_pairs, c_force, c_overlap, c_rij;
    long frames = 0, particle_frames = 0;
    std::int64_t contact_rows = 0;
    std::optional<std::int64_t> last_step;
    std::optional<double> last_particle_gamma;
    bool finished = false;

    hid_t root() const { return file.get(); }
    void write(const Frame& f);
    void close_all();
    void abandon();

    void create_layout(const RunMetadata& meta);
    void create_particles(long n);
    void open_existing();
    void write_particles(const Frame& f, std::int64_t step, double t);
};

void RunWriter::Impl::create_layout(const RunMetadata& meta) {
    const std::string& p = path;
    h5::write_attr_ints(root(), "schema_version", {kRunSchemaVersion}, p);
    h5::write_attr_ints(root(), layout::kCommitted, {0}, p);
    {
        h5::Group g = h5::create_group(root(), "h5md", p);
        h5::write_attr_ints(g.get(), "version", {1, 1}, p);
        h5::Group author = h5::create_group(g.get(), "author", p);
        h5::write_attr_string(author.get(), "name", meta.author.empty() ? "unknown" : meta.author,
                              p);
        h5::Group creator = h5::create_group(g.get(), "creator", p);
        h5::write_attr_string(creator.get(), "name", "jamscope", p);
        h5::write_attr_string(creator.get(), "version", JAM_VERSION, p);
    }
    {
        h5::Group parts = h5::create_group(root(), "particles", p);
        h5::Group disks = h5::create_group(parts.get(), "disks", p);
        h5::Group box = h5::create_group(disks.get(), "box", p);
        h5::write_attr_ints(box.get(), "dimension", {2}, p);
        h5::write_attr_strings(box.get(), "boundary", {"periodic", "periodic"}, p);
        h5::Group conn = h5::create_group(root(), "connectivity", p);
    }
    {
        h5::Group obs = h5::create_group(root(), layout::kObservables, p);
        const auto chunk = static_cast<hsize_t>(opt.chunk_rows);
        bool first = true;
        auto make_group = [&](const char* name) {
            h5::Group g = h5::create_group(obs.get(), name, p);
            if (first) {
                obs_step = h5::create_rows(g.get(), "step", h5::Type::I64, {}, chunk, kInPlace,
                                           p);
                obs_time = h5::create_rows(g.get(), "time", h5::Type::F64, {}, chunk, kInPlace,
                                           p);
                first = false;
            } else {
                // H5MD allows step/time to be hard links to another element's.
                const std::string src = std::string(layout::scalars()[0].name);
                if (H5Lcreate_hard(obs.get(), (src + "/step").c_str(), g.get(), "step",
                                   H5P_DEFAULT, H5P_DEFAULT) < 0 ||
                    H5Lcreate_hard(obs.get(), (src + "/time").c_str(), g.get(), "time",
                                   H5P_DEFAULT, H5P_DEFAULT) < 0)
                    h5::fail(p, std::string("cannot link step/time of observable ") + name);
            }
            return g;
        };
        for (const auto& s : layout::scalars()) {
            h5::Group g = make_group(s.name);
            const h5::Type t = s.kind == layout::Scalar::F64   ? h5::Type::F64
                               : s.kind == layout::Scalar::I32 ? h5::Type::I32
                                                               : h5::Type::I64;
            scalar.push_back(h5::create_rows(g.get(), "value", t, {}, chunk, kInPlace, p));
        }
        if (opt.rigidity)
            for (const auto& s : layout::rigidity_scalars()) {
                h5::Group g = make_group(s.name);
                rigidity.push_back(h5::create_rows(
                    g.get(), "value", s.kind == layout::Scalar::F64 ? h5::Type::F64 : h5::Type::I32,
                    {}, chunk, kInPlace, p));
            }
        h5::Group gs = make_group(layout::kStress);
        stress = h5::create_rows(gs.get(), "value", h5::Type::F64, {2, 2}, chunk, kInPlace, p);
        h5::Group gr = make_group(layout::kStopReason);
        stop_reason = h5::create_string_rows(gr.get(), "value", layout::kStringWidth, chunk,
                                             kInPlace, p);
        h5::Group gp = make_group(layout::kProtocol);
        protocol = h5::create_string_rows(gp.get(), "value", layout::kStringWidth, chunk,
                                          kInPlace, p);
    }
    {
        std::vector<std::string> problems;
        for (const auto& [k, v] : meta.numbers)
            if (auto e = key_problem(k); !e.empty()) problems.push_back(e);
        for (const auto& [k, v] : meta.texts) {
            if (auto e = key_problem(k); !e.empty()) problems.push_back(e);
            if (meta.numbers.count(k)) problems.push_back("parameter '" + k + "' given twice");
        }
        throw_if_problems(problems, p + ": bad run parameters");
        h5::Group g = h5::create_group(root(), layout::kParameters, p);
        for (const auto& [k, v] : meta.numbers) h5::write_array(g.get(), k, h5::Type::F64, {}, &v, p);
        for (const auto& [k, v] : meta.texts) h5::write_string(g.get(), k, v, p);
        h5::write_array(g.get(), "seed", h5::Type::U64, {}, &meta.seed, p);
        h5::write_string(g.get(), "program_version", JAM_VERSION, p);
        h5::write_string(g.get(), "script", meta.script, p);
    }
    h5::flush(root(), p);
}

void RunWriter::Impl::create_particles(long n) {
    const std::string& p = path;
    const auto nn = static_cast<hsize_t>(n);
    const int z = opt.deflate;
    h5::Group disks = h5::open_group(root(), layout::kParticles, p);
    h5::Group pos = h5::create_group(disks.get(), "position", p);
    p_step = h5::create_rows(pos.get(), "step", h5::Type::I64, {}, 64, kInPlace, p);
    p_time = h5::create_rows(pos.get(), "time", h5::Type::F64, {}, 64, kInPlace, p);
    position = h5::create_rows(pos.get(), "value", h5::Type::F64, {nn, 2}, 1, z, p);
    auto linked = [&](hid_t parent, const char* name) {
        h5::Group g = h5::create_group(parent, name, p);
        if (H5Lcreate_hard(disks.get(), "position/step", g.get(), "step", H5P_DEFAULT,
                           H5P_DEFAULT) < 0 ||
            H5Lcreate_hard(disks.get(), "position/time", g.get(), "time", H5P_DEFAULT,
                           H5P_DEFAULT) < 0)
            h5::fail(p, std::string("cannot link step/time of ") + name);
        return g;
    };
    h5::Group img = linked(disks.get(), "image");
    image = h5::create_rows(img.get(), "value", h5::Type::I32, {nn, 2}, 1, z, p);
    h5::Group spc = linked(disks.get(), "species");
    species = h5::create_rows(spc.get(), "value", h5::Type::I32, {nn}, 1, z, p);
    h5::Group dia = linked(disks.get(), "diameter");
    diameter = h5::create_rows(dia.get(), "value", h5::Type::F64, {nn}, 1, z, p);
    h5::Group box = h5::open_group(disks.get(), "box", p);
    h5::Group edg = linked(box.get(), "edges");
    edges = h5::create_rows(edg.get(), "value", h5::Type::F64, {2, 2}, 64, kInPlace, p);
    h5::Group conn = h5::open_group(root(), "connectivity", p);
    h5::Group con = linked(conn.get(), "contacts");
    h5::write_attr_string(con.get(), "particles_group", "/particles/disks", p);
    const auto cc = static_cast<hsize_t>(opt.contact_chunk);
    c_offset = h5::create_rows(con.get(), "offset", h5::Type::I64, {}, 64, kInPlace, p);
    c_count = h5::create_rows(con.get(), "count", h5::Type::I32, {}, 64, kInPlace, p);
    c_pairs = h5::create_rows(con.get(), "value", h5::Type::I32, {2}, cc, kInPlace, p);
    c_force = h5::create_rows(con.get(), "force", h5::Type::F64, {}, cc, kInPlace, p);
    c_overlap = h5::create_rows(con.get(), "overlap", h5::Type::F64, {}, cc, kInPlace, p);
    c_rij = h5::create_rows(con.get(), "rij", h5::Type::F64, {2}, cc, kInPlace, p);
    have_particles = true;
    n_particles = n;
}

void RunWriter::Impl::open_existing() {
    const std::string& p = path;
    const auto v = h5::read_attr_ints(root(), "schema_version", p);
    if (v.size() != 1 || v[0] != kRunSchemaVersion)
        throw InputError(p + ": unsupported run-file schema version " +
                         (v.empty() ? std::string("?") : std::to_string(v[0])) +
                         " (this jamscope writes version " + std::to_string(kRunSchemaVersion) +
                         ")");
    h5::Group obs = h5::open_group(root(), layout::kObservables, p);
    layout::require_scalars(root(), p, "appended to");
    const std::string first = layout::scalars()[0].name;
    obs_step = h5::open_dataset(obs.get(), first + "/step", p, true);
    obs_time = h5::open_dataset(obs.get(), first + "/time", p, true);
    for (const auto& s : layout::scalars())
        scalar.push_back(h5::open_dataset(obs.get(), std::string(s.name) + "/value", p, true));
    // A file that has the rigidity series keeps getting it, whatever the options say.
    if (h5::exists(obs.get(), std::string(layout::rigidity_scalars()[0].name) + "/value"))
        for (const auto& s : layout::rigidity_scalars())
            rigidity.push_back(
                h5::open_dataset(obs.get(), std::string(s.name) + "/value", p, true));
    stress = h5::open_dataset(obs.get(), std::string(layout::kStress) + "/value", p, true);
    stop_reason =
        h5::open_dataset(obs.get(), std::string(layout::kStopReason) + "/value", p, true);
    protocol = h5::open_dataset(obs.get(), std::string(layout::kProtocol) + "/value", p, true);
    frames = static_cast<long>(h5::shape(obs_step.get(), p)[0]);
    if (frames > 0)
        last_step = h5::read_rows<std::int64_t>(obs_step.get(), frames - 1, 1, p)[0];
    if (h5::exists(root(), std::string(layout::kParticles) + "/position")) {
        h5::Group d = h5::open_group(root(), layout::kParticles, p);
        p_step = h5::open_dataset(d.get(), "position/step", p, true);
        p_time = h5::open_dataset(d.get(), "position/time", p, true);
        position = h5::open_dataset(d.get(), "position/value", p, true);
        image = h5::open_dataset(d.get(), "image/value", p, true);
        species = h5::open_dataset(d.get(), "species/value", p, true);
        diameter = h5::open_dataset(d.get(), "diameter/value", p, true);
        edges = h5::open_dataset(d.get(), "box/edges/value", p, true);
        h5::Group c = h5::open_group(root(), layout::kContacts, p);
        c_offset = h5::open_dataset(c.get(), "offset", p, true);
        c_count = h5::open_dataset(c.get(), "count", p, true);
        c_pairs = h5::open_dataset(c.get(), "value", p, true);
        c_force = h5::open_dataset(c.get(), "force", p, true);
        c_overlap = h5::open_dataset(c.get(), "overlap", p, true);
        c_rij = h5::open_dataset(c.get(), "rij", p, true);
        have_particles = true;
        n_particles = static_cast<long>(h5::shape(position.get(), p).at(1));
        particle_frames = static_cast<long>(h5::shape(p_step.get(), p)[0]);
        contact_rows = static_cast<std::int64_t>(h5::shape(c_pairs.get(), p)[0]);
        if (particle_frames > 0)
            last_particle_gamma = h5::read_rows<double>(p_time.get(), particle_frames - 1, 1, p)[0];
    }
}

void RunWriter::Impl::write_particles(const Frame& f, std::int64_t step, double t) {
    const std::string& p = path;
    const Configuration& c = f.config;
    if (!have_particles) create_particles(c.size());
    if (c.size() != n_particles)
        throw InputError(p + ": frame " + std::to_string(f.index) + " has " +
                         std::to_string(c.size()) + " particles; this run file holds " +
                         std::to_string(n_particles));
    if (c.positions.cols() != c.size() || c.images.cols() != c.size() ||
        c.species.size() != c.size())
        throw InputError(p + ": frame " + std::to_string(f.index) +
                         " has inconsistent array sizes");
    h5::append_rows(p_step.get(), h5::Type::I64, &step, 1, p);
    h5::append_rows(p_time.get(), h5::Type::F64, &t, 1, p);
    // Eigen 2xN column-major storage is exactly the row-major [N, 2] layout.
    h5::append_rows(position.get(), h5::Type::F64, c.positions.data(), 1, p);
    h5::append_rows(image.get(), h5::Type::I32, c.images.data(), 1, p);
    h5::append_rows(species.get(), h5::Type::I32, c.species.data(), 1, p);
    h5::append_rows(diameter.get(), h5::Type::F64, c.diameters.data(), 1, p);
    const double e[4] = {c.box.lx(), 0.0, c.box.strain() * c.box.ly(), c.box.ly()};
    h5::append_rows(edges.get(), h5::Type::F64, e, 1, p);
    const auto m = static_cast<hsize_t>(f.contacts.size());
    std::vector<int> pairs(2 * m);
    std::vector<double> force(m), overlap(m), rij(2 * m);
    for (size_t k = 0; k < f.contacts.size(); ++k) {
        const Contact& ct = f.contacts[k];
        pairs[2 * k] = ct.i;
        pairs[2 * k + 1] = ct.j;
        force[k] = ct.force;
        overlap[k] = ct.overlap;
        rij[2 * k] = ct.rij.x();
        rij[2 * k + 1] = ct.rij.y();
    }
    h5::append_rows(c_pairs.get(), h5::Type::I32, pairs.data(), m, p);
    h5::append_rows(c_force.get(), h5::Type::F64, force.data(), m, p);
    h5::append_rows(c_overlap.get(), h5::Type::F64, overlap.data(), m, p);
    h5::append_rows(c_rij.get(), h5::Type::F64, rij.data(), m, p);
    const int count = static_cast<int>(m);
    h5::append_rows(c_offset.get(), h5::Type::I64, &contact_rows, 1, p);
    h5::append_rows(c_count.get(), h5::Type::I32, &count, 1, p);
    contact_rows += static_cast<std::int64_t>(m);
    ++particle_frames;
    last_particle_gamma = t;
}

RunWriter::RunWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

RunWriter::RunWriter(const std::string& path, const RunMetadata& meta,
                     const RunWriterOptions& options)
    : impl_(std::make_unique<Impl>()) {
    throw_if_problems(options.problems(), path + ": bad run-writer options");
    impl_->path = path;
    impl_->opt = options;
    impl_->file = h5::create_file(path, options.overwrite);
    impl_->create_layout(meta);
}

std::unique_ptr<RunWriter> RunWriter::append(const std::string& path, long keep_frames,
                                             const RunWriterOptions& options) {
    throw_if_problems(options.problems(), path + ": bad run-writer options");
    truncate_run_file(path, keep_frames);
    auto impl = std::make_unique<Impl>();
    impl->path = path;
    impl->opt = options;
    impl->file = h5::open_file(path, true);
    impl->open_existing();
    return std::unique_ptr<RunWriter>(new RunWriter(std::move(impl)));
}

RunWriter::~RunWriter() {
    try {
        finish();
    } catch (...) {
        // A destructor must not throw; finish() is where callers see close errors.
    }
}

void RunWriter::consume(const FramePtr& frame) {
    JAM_ASSERT(frame, "RunWriter::consume needs a frame");
    write(*frame);
}

void RunWriter::write(const Frame& f) {
    Impl& m = *impl_;
    h5::quiet();
    if (m.finished) throw InputError(m.path + ": run file already closed; cannot add frames");
    if (m.last_step && f.index <= *m.last_step)
        throw InputError(m.path + ": frame index " + std::to_string(f.index) +
                         " is not after the last written frame " + std::to_string(*m.last_step));
    if (m.have_particles && f.config.size() != m.n_particles &&
        m.opt.schedule.due(f, m.last_particle_gamma))
        throw InputError(m.path + ": frame " + std::to_string(f.index) + " has " +
                         std::to_string(f.config.size()) + " particles; this run file holds " +
                         std::to_string(m.n_particles));
    try {
        m.write(f);
    } catch (const InputError&) {
        m.abandon();
        throw;
    }
}

// After a failed write (disk full...) the library's in-memory metadata describes space that
// never reached the disk; letting H5Fclose flush it would leave a superblock whose end-of-file
// lies past the real end, which HDF5 then refuses to open. So the file descriptor is pointed
// at /dev/null before closing: the file keeps the state of the last successful H5Fflush, i.e.
// every frame written before the failure stays readable.
void RunWriter::Impl::abandon() {
    if (file.valid()) {
        void* handle = nullptr;
        if (H5Fget_vfd_handle(file.get(), H5P_DEFAULT, &handle) >= 0 && handle) {
            const int fd = *static_cast<int*>(handle);
            const int null_fd = ::open("/dev/null", O_WRONLY);
            if (null_fd >= 0) {
                ::dup2(null_fd, fd);
                ::close(null_fd);
            }
        }
    }
    finished = true;
    close_all();
    file.reset();
    H5Eclear2(H5E_DEFAULT);
}

void RunWriter::Impl::write(const Frame& f) {
    Impl& m = *this;
    const std::string& p = m.path;
    const std::int64_t step = f.index;
    const double t = f.config.box.strain();
    // Particles first, observables last, then the commit counter: a reader trusts only rows
    // present in every observable dataset, so a frame cut short by a crash just disappears.
    if (m.opt.schedule.due(f, m.last_particle_gamma)) m.write_particles(f, step, t);
    h5::append_rows(m.obs_step.get(), h5::Type::I64, &step, 1, p);
    h5::append_rows(m.obs_time.get(), h5::Type::F64, &t, 1, p);
    const auto& table = layout::scalars();
    for (size_t k = 0; k < table.size(); ++k) {
        const double v = table[k].get(f);
        if (table[k].kind == layout::Scalar::F64) {
            h5::append_rows(m.scalar[k].get(), h5::Type::F64, &v, 1, p);
        } else if (table[k].kind == layout::Scalar::I32) {
            const int iv = static_cast<int>(v);
            h5::append_rows(m.scalar[k].get(), h5::Type::I32, &iv, 1, p);
        } else {
            const auto lv = static_cast<std::int64_t>(v);
            h5::append_rows(m.scalar[k].get(), h5::Type::I64, &lv, 1, p);
        }
    }
    if (!m.rigidity.empty()) {
        const RigidityResult rr = rigid_clusters(f);
        const auto& rt = layout::rigidity_scalars();
        for (size_t k = 0; k < rt.size(); ++k) {
            const double v = rt[k].get(rr);
            if (rt[k].kind == layout::Scalar::F64) {
                h5::append_rows(m.rigidity[k].get(), h5::Type::F64, &v, 1, p);
            } else {
                const int iv = static_cast<int>(v);
                h5::append_rows(m.rigidity[k].get(), h5::Type::I32, &iv, 1, p);
            }
        }
    }
    const Mat2& s = f.obs.stress;
    const double sv[4] = {s(0, 0), s(0, 1), s(1, 0), s(1, 1)};
    h5::append_rows(m.stress.get(), h5::Type::F64, sv, 1, p);
    h5::append_string_row(m.stop_reason.get(), f.obs.stop_reason, p);
    h5::append_string_row(m.protocol.get(), f.protocol, p);
    ++m.frames;
    m.last_step = step;
    // Two flushes: the frame's data and metadata reach the file before the counter that makes
    // the row visible. With one, a writer killed inside H5Fflush (which writes metadata in no
    // particular order) could leave the new counter on disk but not the particle datasets'
    // extent or chunk index, i.e. a visible row whose particles read as missing or as zeros.
    h5::flush(m.root(), p);
    h5::write_attr_ints(m.root(), layout::kCommitted, {static_cast<int>(m.frames)}, p);
    h5::flush(m.root(), p);
}

void RunWriter::finish() {
    Impl& m = *impl_;
    if (m.finished) return;
    m.finished = true;
    h5::quiet();
    m.close_all();
    if (m.file.valid()) {
        const bool flushed = H5Fflush(m.file.get(), H5F_SCOPE_LOCAL) >= 0;
        if (!m.file.reset() || !flushed) h5::fail(m.path, "cannot close run file (disk full?)");
    }
}

void RunWriter::Impl::close_all() {
    Impl& m = *this;
    // Datasets before the file, so the file close is the last (and reporting) step.
    for (h5::Dataset* d : {&m.obs_step, &m.obs_time, &m.stress, &m.stop_reason, &m.protocol,
                           &m.p_step, &m.p_time, &m.edges, &m.position, &m.image, &m.species,
                           &m.diameter, &m.c_offset, &m.c_count, &m.c_pairs, &m.c_force,
                           &m.c_overlap, &m.c_rij})
        d->reset();
    m.scalar.clear();
    m.rigidity.clear();
}

long RunWriter::frames_written() const { return impl_->frames; }
long RunWriter::particle_frames_written() const { return impl_->particle_frames; }
const std::string& RunWriter::path() const { return impl_->path; }

}  // namespace jam::io
