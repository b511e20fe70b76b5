#include "ProjContext.h"

#include <dlfcn.h>

namespace apsida::geodesy {

namespace {

core::Result<const ProjApi*> openProj() {
    // Kept for the program's life: PROJ's objects may be destroyed at exit.
    void* library = dlopen(APSIDA_PROJ_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
        const char* why = dlerror();
        return core::Error{std::string("cannot load PROJ (" APSIDA_PROJ_SONAME ")") +
                           (why != nullptr ? std::string(": ") + why : std::string())};
    }
    static ProjApi api;
#define APSIDA_PROJ_RESOLVE(name)                                          \
    api.name = reinterpret_cast<decltype(&::name)>(dlsym(library, #name)); \
    if (api.name == nullptr)                                               \
        return core::Error{"PROJ (" APSIDA_PROJ_SONAME ") has no " #name};
    APSIDA_PROJ_FUNCTIONS(APSIDA_PROJ_RESOLVE)
#undef APSIDA_PROJ_RESOLVE
    return &api;
}

}  // namespace

const core::Result<const ProjApi*>& loadProj() {
    static const core::Result<const ProjApi*> loaded = openProj();
    return loaded;
}

const ProjApi& pj() {
    return *loadProj().value();
}

PJ_COORD projCoord(double x, double y, double z, double t) {
    PJ_COORD c;
    c.v[0] = x;
    c.v[1] = y;
    c.v[2] = z;
    c.v[3] = t;
    return c;
}

ProjContext::ProjContext() : context_(pj().proj_context_create()) {
    pj().proj_context_set_enable_network(context_, 0);
    pj().proj_log_func(context_, this, &ProjContext::log);
    pj().proj_log_level(context_, PJ_LOG_ERROR);
}

ProjContext::~ProjContext() {
    pj().proj_context_destroy(context_);
}

void ProjContext::log(void* self, int /*level*/, const char* message) {
    if (self != nullptr && message != nullptr)
        static_cast<ProjContext*>(self)->lastMessage_ = message;
}

std::string ProjContext::error(std::string_view what) {
    std::string detail = lastMessage_;
    const int err = pj().proj_context_errno(context_);
    if (detail.empty() && err != 0) {
        const char* text = pj().proj_context_errno_string(context_, err);
        detail = text != nullptr ? text : "error " + std::to_string(err);
    }
    lastMessage_.clear();
    std::string out(what);
    if (!detail.empty())
        out += ": " + detail;
    return out;
}

core::Result<ProjContext::Object> ProjContext::create(const std::string& definition) {
    Object object(pj().proj_create(context_, definition.c_str()));
    if (!object)
        return core::Error{error("PROJ does not know " + definition)};
    return object;
}

core::Result<ProjContext::Object> ProjContext::crsToCrs(const PJ* source, const PJ* target) {
    const Object operation(
        pj().proj_create_crs_to_crs_from_pj(context_, source, target, nullptr, nullptr));
    if (!operation)
        return core::Error{error("PROJ finds no coordinate operation")};
    Object normalised(pj().proj_normalize_for_visualization(context_, operation.get()));
    if (!normalised)
        return core::Error{error("PROJ cannot normalise the axis order")};
    return normalised;
}

}  // namespace apsida::geodesy
