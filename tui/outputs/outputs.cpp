#include "tui/outputs/outputs.hpp"

#include "engine/errors.hpp"
#include "tui/outputs/slot.hpp"

namespace jam::tui {

Outputs::Outputs() = default;

Outputs::~Outputs() {
    try {
        close_all();
    } catch (...) {  // a destructor must not throw; close_all() was the chance to report
    }
}

std::vector<FrameSink*> Outputs::sinks() const {
    std::vector<FrameSink*> out;
    for (const auto& s : slots_) out.push_back(s->sink.get());
    return out;
}

FrameSink* Outputs::sink(const std::string& which) const {
    for (const auto& s : slots_)
        if (s->kind == which) return s->sink.get();
    return nullptr;
}

std::string Outputs::close(const std::string& which) {
    for (auto it = slots_.begin(); it != slots_.end(); ++it) {
        if ((*it)->kind != which) continue;
        std::unique_ptr<Slot> slot = std::move(*it);
        slots_.erase(it);
        slot->sink->finish();
        return which + ": closed " + slot->path + (slot->summary ? " (" + slot->summary() + ")" : "");
    }
    return "";
}

void Outputs::close_all() {
    std::string first_error;
    while (!slots_.empty()) {
        try {
            close(slots_.front()->kind);
        } catch (const std::exception& e) {
            if (first_error.empty()) first_error = e.what();
        }
    }
    if (!first_error.empty()) throw InputError(first_error);
}

std::string Outputs::describe() const {
    if (slots_.empty()) return "none";
    std::string s;
    for (const auto& slot : slots_)
        s += (s.empty() ? "" : ", ") + slot->kind + " -> " + slot->path +
             (slot->summary ? " (" + slot->summary() + ")" : "");
    return s;
}

}  // namespace jam::tui
