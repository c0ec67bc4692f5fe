#include "Codec/FfmpegLog.hpp"

extern "C" {
#include <libavutil/log.h>
}

namespace lf::codec {

void limitFfmpegLogToErrors() {
    av_log_set_level(AV_LOG_ERROR);
}

} // namespace lf::codec
