// The console's side of the storage (jam_io) and renderer (jam_viz) layers: file formats chosen
// from extensions, the run file and movie that stay open across commands (`dump`, `record`),
// and pictures. Every function throws jam::InputError naming the file; when a layer was not
// built, the message says so.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "sweep/ensemble.hpp"
#include "engine/protocols/training.hpp"
#include "tui/language/parser.hpp"
#include "tui/session/history.hpp"
#include "tui/outputs/terminal_image.hpp"
#include "viz/style.hpp"  // viz::ColorBy and its Coloring table (no renderer needed to name it)

#ifndef JAM_TUI_HAVE_IO
#define JAM_TUI_HAVE_IO 0
#endif
#ifndef JAM_TUI_HAVE_VIZ
#define JAM_TUI_HAVE_VIZ 0
#endif

namespace jam::tui {

class Outputs;

bool have_storage();   // jam_io linked
bool have_renderer();  // jam_viz linked

// "auto" resolved from the extension: h5, checkpoint, lammps, dump, xyz, csv, png, mp4 ...
std::string format_from_path(const std::string& path, const std::string& format,
                             const std::string& what);

struct Metadata {
    std::string script;                     // the command script so far
    std::map<std::string, double> numbers;  // session parameters
    std::map<std::string, std::string> texts;
};

struct LoadedState {
    Configuration config;
    FramePtr frame;                       // the frame read (run files), else null
    std::unique_ptr<FrameSource> frames;  // run files: every particle frame
    long position = -1;                   // index into frames
    std::vector<HistoryPoint> history;    // run files: observables of every row
    std::string description;
    std::optional<double> phi_j0;         // phi_J0 the file records (saved after train/jam)
};

// load FILE [format=] [frame=] [diameters=]
LoadedState load_state(const std::string& path, const std::string& format, long frame,
                       const std::string& diameters);
// save / export of one frame (or, for run-wide forms, every frame of `run`).
// Returns a description of every file written.
std::vector<std::string> save_state(const Frame& frame, const FrameSource* run,
                                    const std::string& path, const std::string& format,
                                    bool overwrite, const Metadata& meta);

// The disk colourings of render and record (`color=`): one table beside viz::ColorBy.
using viz::Coloring;
using viz::coloring;
using viz::coloring_table;

// Picture keys shared by render and record.
struct PictureOptions {
    int width = 800, height = 800;
    Coloring color = coloring_table().front();
    bool contacts = false, forces = true, rattlers = true, overlay = true, images = true;
    bool log_axes = false;
    int zoom = -1;            // particle to centre on (-1: whole box)
    double zoom_width = 6.0;  // half-width of the zoomed view (sigma_S)
};
PictureOptions picture_options(const Command& c);

// ---- checkpoints of the long runs (train, shear; the schema is the storage layer's,
// storage/protocol_checkpoints.hpp) ----

// What a checkpoint of a training or shear run gives back to continue it.
struct RunCheckpoint {
    std::string protocol;  // "train", "shear", or what else wrote it
    Configuration config;
    // Physics settings it was run with (ParameterSpec::physics), NAME -> number; empty if an
    // older jamscope wrote it.
    std::map<std::string, double> settings;
    std::optional<long> frame_counter;  // the next run-wide frame index
    // The run file that was open (path, cadence, rows written at the checkpoint).
    std::optional<std::string> run_path;
    long run_frames = 0;
    long run_every = 1;
    TrainingParams training;  // protocol "train": its parameters, `resume` its state
    ShearParams shear;        // protocol "shear": its parameters from its start_step
};
// Reads PATH; `where` starts its messages ("train continue"). Without the storage layer:
// "WHERE: needs the storage library (built without HDF5)".
RunCheckpoint read_run_checkpoint(const std::string& path, const std::string& where);

// What every checkpoint records beside the protocol's own fields.
struct CheckpointStamp {
    std::map<std::string, double> settings;  // as RunCheckpoint::settings
    std::string minimizer;                   // for a reader of the file
    const Outputs* outputs = nullptr;  // the open run file's position, if any
};
// Hooks that write PATH when the protocol calls them (on the worker). The shear's runs right
// after the step's frame went to the sinks, so the open run file's row count matches the
// checkpointed state; the training's reads the next frame index from `frame_counter`.
std::function<void(const Configuration&, long, long)> shear_checkpointer(
    const ShearParams& p, const std::string& path, CheckpointStamp stamp);
std::function<void(const Configuration&, const TrainingState&)> training_checkpointer(
    const TrainingParams& p, const std::string& path, CheckpointStamp stamp,
    const long* frame_counter);
// `sweep states=on`: each replica's phi_J0 state into DIR (storage/checkpoint.hpp).
std::function<void(const sweep::ReplicaSpec&, const Configuration&, double)> trained_state_writer(
    const std::string& dir);

class Renderer;  // the console's renderer (lazy GL context), defined in outputs/media.cpp
std::shared_ptr<Renderer> make_renderer();  // shared_ptr: the deleter is bound where complete
// `reference`: the earlier frame for color=d2min|nonaffine and the non-affine arrows.
void render_png(Renderer& r, const Frame& frame, const std::vector<HistoryPoint>& history,
                const PictureOptions& o, const std::string& path, const Frame* reference = nullptr);
// The dashboard's preview: the same renderer as `render` (no overlay), supersampled and
// box-filtered down to width x height pixels (RGB, row 0 at the top), in one of
// preview_colorings(). zoom >= 1 magnifies around the world
// point (cx, cy); zoom 1 shows the whole cell. Without jam_viz: the terminal rasteriser.
struct PreviewView {
    std::string color = "species";  // one of preview_colorings()
    double zoom = 1, cx = 0, cy = 0;
};
// The preview's colour modes (the dashboard's F7 cycle): the colourings of coloring_table() that
// need no earlier frame, in its order, then "forces" (pale disks under the force chains).
const std::vector<std::string>& preview_colorings();
RgbImage render_preview(Renderer& r, const Frame& frame, const PreviewView& view, int width,
                        int height);
// A plot of y against gamma as a PNG (viz plots).
void plot_png(Renderer& r, const std::vector<HistoryPoint>& history, const std::string& y,
              const std::string& log, const std::string& path);

// A generic x-y plot as a PNG (the analyses' histograms).
struct XYSeries {
    std::string name;
    std::vector<double> x, y;
    bool markers = false;  // line and markers (else a dashed line)
};
void plot_xy_png(Renderer& r, const std::string& title, const std::string& xlabel,
                 const std::string& ylabel, bool log_y, const std::vector<XYSeries>& series,
                 const std::string& path);

// Sinks that stay open across commands. finish() is called when they are closed.
class Outputs {
  public:
    Outputs();
    ~Outputs();
    std::vector<FrameSink*> sinks() const;
    FrameSink* sink(const std::string& which) const;  // "dump" or "record"; null if closed
    // rigidity: also write the per-frame rigidity series (storage/run_writer.hpp).
    void open_run(const std::string& path, long every, bool overwrite, const Metadata& meta,
                  bool rigidity = false);
    // Re-open a run file to continue it after its first keep_frames observable rows (resume
    // from a checkpoint); later rows are dropped.
    void append_run(const std::string& path, long keep_frames, long every);
    // The open run file and how many observable rows it holds (for checkpoints).
    struct RunPosition {
        std::string path;
        long frames = 0;
        long every = 1;
    };
    std::optional<RunPosition> run_position() const;
    // every > 1: every k-th frame; else frames > 0: that many frames per shear run, picked
    // evenly in applied strain (viz::pick_frames); frames 0: every frame.
    void open_movie(const std::string& path, const PictureOptions& o, int fps, long every,
                    long frames, bool overwrite);
    // Tells the movie (if one is recording with a frame budget) the schedule of the shear run
    // about to start: protocol "shear", "cyclic" or "npshear"; log_until: end of the schedule's
    // log-spaced part (0: none).
    void plan_run(const std::string& protocol, const std::vector<double>& increments,
                  double log_until);
    // Close one ("dump" or "record"); returns a line describing what was written.
    std::string close(const std::string& which);
    void close_all();
    std::string describe() const;

  private:
    struct Slot;
    std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace jam::tui
