#include "ProjContext.h"

namespace apsida::geodesy {

ProjContext::ProjContext() : context_(proj_context_create()) {
    proj_context_set_enable_network(context_, 0);
    proj_log_func(context_, this, &ProjContext::log);
    proj_log_level(context_, PJ_LOG_ERROR);
}

ProjContext::~ProjContext() {
    proj_context_destroy(context_);
}

void ProjContext::log(void* self, int /*level*/, const char* message) {
    if (self != nullptr && message != nullptr)
        static_cast<ProjContext*>(self)->lastMessage_ = message;
}

std::string ProjContext::error(std::string_view what) {
    std::string detail = lastMessage_;
    const int err = proj_context_errno(context_);
    if (detail.empty() && err != 0) {
        const char* text = proj_context_errno_string(context_, err);
        detail = text != nullptr ? text : "error " + std::to_string(err);
    }
    lastMessage_.clear();
    std::string out(what);
    if (!detail.empty())
        out += ": " + detail;
    return out;
}

core::Result<ProjContext::Object> ProjContext::create(const std::string& definition) {
    Object object(proj_create(context_, definition.c_str()));
    if (!object)
        return core::Error{error("PROJ does not know " + definition)};
    return object;
}

core::Result<ProjContext::Object> ProjContext::crsToCrs(const PJ* source, const PJ* target) {
    const Object operation(
        proj_create_crs_to_crs_from_pj(context_, source, target, nullptr, nullptr));
    if (!operation)
        return core::Error{error("PROJ finds no coordinate operation")};
    Object normalised(proj_normalize_for_visualization(context_, operation.get()));
    if (!normalised)
        return core::Error{error("PROJ cannot normalise the axis order")};
    return normalised;
}

}  // namespace apsida::geodesy
