#include "driver/output.hpp"

#include "core/config.hpp"
#include "model/model.hpp"

namespace floes {

struct OutputSchedule::Impl {};

void declare_output_config(Schema&) {}

OutputSchedule::OutputSchedule(const Config&, const Model&, const std::string&, const DateTime&,
                               Calendar)
    : impl_(std::make_unique<Impl>()) {}
OutputSchedule::~OutputSchedule() = default;
void OutputSchedule::begin(const Model&) {}
void OutputSchedule::after_step(const Model&, double) {}
void OutputSchedule::finish(const Model&) {}

}  // namespace floes
