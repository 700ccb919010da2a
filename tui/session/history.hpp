// What the console keeps of runs for display: the stress-strain history and the frames that
// `frame N` steps through. Shared by the session and the output writers.
#pragma once

#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/frame.hpp"
#include "engine/protocols/shear_record.hpp"

namespace jam::tui {

// One point of the live stress-strain history (dashboard plots, `plot`, the movie panel): a
// shear step's record (its fields are shear_record_fields()) and where it lies in its run.
struct HistoryPoint : ShearRecord {
    // strain: the applied strain of the run (box strain minus the run's origin), the paper's
    // gamma and the x axis of every plot; gamma (ShearRecord): the box strain (Lees-Edwards
    // offset / L_y).
    double strain = 0;

    HistoryPoint() = default;
    HistoryPoint(const ShearRecord& r, double strain_origin)
        : ShearRecord(r), strain(r.gamma - strain_origin) {}
};

// The quantities `plot Y` draws against the applied strain: the observable_fields() with a
// `plot` word (engine/observables.hpp), in their order. The Y argument's choices are these words.
struct PlotQuantity {
    const char* name;
    const char* field;  // a name in shear_record_fields()
};
inline const std::vector<PlotQuantity>& plot_quantities() {
    static const std::vector<PlotQuantity> table = [] {
        std::vector<PlotQuantity> t;
        for (const ObservableField& o : observable_fields())
            if (o.plot) {
                JAM_ASSERT(o.views & ObservableField::kRecord,
                           "plot_quantities: a plotted observable must be a record field "
                           "(kRecord in its views): plots read the shear history");
                t.push_back({o.plot, o.name});
            }
        return t;
    }();
    return table;
}
// The value of quantity `y` (a plot_quantities() word) at h.
inline double plot_value(const HistoryPoint& h, const std::string& y) {
    for (const PlotQuantity& q : plot_quantities())
        if (y == q.name) return field_number(h, shear_record_field(q.field));
    JAM_ASSERT(false, "plot_value: the Y choices come from plot_quantities()");
    return 0;
}

// Frames that `frame N` moves through: the loaded run file, or the frames of the last run.
class FrameSource {
public:
    virtual ~FrameSource() = default;
    virtual long count() const = 0;
    virtual FramePtr get(long i) const = 0;  // throws InputError if i has no particle data
    virtual std::string describe() const = 0;
};

}  // namespace jam::tui
