#pragma once
// A PROJ context of its own (PROJ contexts are not shared between threads): network access off,
// so PROJ reads nothing but its database proj.db (and local grids, which the EPSG operations used
// here do not need); PROJ's log is caught, not printed, and the last message goes into the
// errors. Internal to apsida_geodesy: the only file besides its .cpp that includes proj.h.
//
// PROJ is loaded on first use (dlopen of its soname, functions by dlsym: projApi()), not linked:
// a program that never projects onto a PROJ grid (UTM is GeographicLib's) loads neither PROJ nor
// what PROJ pulls in (curl, TLS, Kerberos, LDAP, sqlite, libtiff), which was most of
// apsida-cli's start-up time (docs/PERFORMANCE.md, issue 17). proj.h is used for its types only.

#include <proj.h>

#include <memory>
#include <string>
#include <string_view>

#include "core/base/Result.h"

namespace apsida::geodesy {

// The PROJ functions apsida_geodesy calls, one X(name) each.
#define APSIDA_PROJ_FUNCTIONS(X)        \
    X(proj_context_create)              \
    X(proj_context_destroy)             \
    X(proj_context_errno)               \
    X(proj_context_errno_string)        \
    X(proj_context_set_enable_network)  \
    X(proj_create)                      \
    X(proj_create_crs_to_crs_from_pj)   \
    X(proj_crs_get_geodetic_crs)        \
    X(proj_destroy)                     \
    X(proj_ellipsoid_get_parameters)    \
    X(proj_errno)                       \
    X(proj_errno_reset)                 \
    X(proj_factors)                     \
    X(proj_get_area_of_use)             \
    X(proj_get_ellipsoid)               \
    X(proj_get_name)                    \
    X(proj_get_type)                    \
    X(proj_log_func)                    \
    X(proj_log_level)                   \
    X(proj_normalize_for_visualization) \
    X(proj_trans)                       \
    X(proj_trans_get_last_used_operation)

/// PROJ's functions, resolved once from the shared library (thread-safe).
struct ProjApi {
#define APSIDA_PROJ_MEMBER(name) decltype(&::name) name = nullptr;
    APSIDA_PROJ_FUNCTIONS(APSIDA_PROJ_MEMBER)
#undef APSIDA_PROJ_MEMBER
};

/// PROJ loaded (on the first call), or why it could not be ("cannot load PROJ (libproj.so.25):
/// dlerror's text").
const core::Result<const ProjApi*>& loadProj();
/// The loaded PROJ; only after loadProj() succeeded.
const ProjApi& pj();
/// A coordinate (proj_coord without the call).
PJ_COORD projCoord(double x, double y, double z, double t);

class ProjContext {
  public:
    struct Destroy {
        void operator()(PJ* object) const { pj().proj_destroy(object); }
    };
    using Object = std::unique_ptr<PJ, Destroy>;

    /// Needs loadProj() to have succeeded.
    ProjContext();
    ~ProjContext();
    ProjContext(const ProjContext&) = delete;
    ProjContext& operator=(const ProjContext&) = delete;

    [[nodiscard]] PJ_CONTEXT* get() const { return context_; }

    /// A CRS or operation from a definition PROJ understands ("EPSG:28413").
    core::Result<Object> create(const std::string& definition);
    /// The operation from one CRS to another, normalised to longitude-latitude and
    /// easting-northing order (proj_normalize_for_visualization); PROJ keeps every candidate and
    /// picks per point the most accurate one whose area of use holds it.
    core::Result<Object> crsToCrs(const PJ* source, const PJ* target);

    /// "what: PROJ's last logged message" (or the context's error number's text); clears the
    /// message.
    std::string error(std::string_view what);

  private:
    static void log(void* self, int level, const char* message);

    PJ_CONTEXT* context_ = nullptr;
    std::string lastMessage_;
};

}  // namespace apsida::geodesy
