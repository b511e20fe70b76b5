#pragma once
// A PROJ context of its own (PROJ contexts are not shared between threads): network access off,
// so PROJ reads nothing but its database proj.db (and local grids, which the EPSG operations used
// here do not need); PROJ's log is caught, not printed, and the last message goes into the
// errors. Internal to apsida_geodesy: the only file besides its .cpp that includes proj.h.

#include <proj.h>

#include <memory>
#include <string>
#include <string_view>

#include "core/base/Result.h"

namespace apsida::geodesy {

class ProjContext {
  public:
    struct Destroy {
        void operator()(PJ* object) const { proj_destroy(object); }
    };
    using Object = std::unique_ptr<PJ, Destroy>;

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
