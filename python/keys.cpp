#include "python/keys.hpp"

#include "viz/style_keys.hpp"

namespace jam::python {

#define JAM_KEY_TABLE(function, label, keys)      \
    const KeyTable& function() {                  \
        static const KeyTable table(label, keys); \
        return table;                             \
    }

JAM_KEY_TABLE(packing_table, "packing", packing_keys())
JAM_KEY_TABLE(minimize_table, "minimize", minimize_keys())
JAM_KEY_TABLE(shear_table, "shear", shear_keys())
JAM_KEY_TABLE(train_table, "train", train_keys())
JAM_KEY_TABLE(jam_table, "jam", jam_keys())
JAM_KEY_TABLE(prepare_table, "prepare", prepare_keys())
JAM_KEY_TABLE(phij_table, "phij", phij_keys())
JAM_KEY_TABLE(rigidity_table, "analyze", rigidity_keys())
JAM_KEY_TABLE(d2min_table, "analyze", d2min_keys())
JAM_KEY_TABLE(forces_table, "analyze", force_keys())
JAM_KEY_TABLE(render_table, "render", viz::style_keys())

#undef JAM_KEY_TABLE

}  // namespace jam::python
