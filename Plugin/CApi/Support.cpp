#include "CApi/Handles.hpp"

#include <cstring>

namespace lf::capi {

namespace {
thread_local std::string lastError; // the only per-thread state: the text of the latest error (cf. dlerror)
constexpr std::uint32_t kMaxStructSize = 4096;
} // namespace

void Log::operator()(lf_log_level level, const std::string& message) const {
    if (callback)
        callback(level, message.c_str(), user);
}

gpu::LogCallback forwardLog(const Log& log) {
    if (!log.callback)
        return {};
    return [log](gpu::LogLevel level, std::string_view message) {
        const lf_log_level mapped = level == gpu::LogLevel::Error     ? LF_LOG_ERROR
                                    : level == gpu::LogLevel::Warning ? LF_LOG_WARNING
                                    : level == gpu::LogLevel::Info    ? LF_LOG_INFO
                                                                      : LF_LOG_DEBUG;
        log(mapped, std::string(message));
    };
}

lf_result resultOf(Errc category) {
    switch (category) {
    case Errc::InvalidArgument:
        return LF_ERROR_INVALID_VALUE;
    case Errc::BadAsset:
        return LF_ERROR_ASSET;
    case Errc::OutOfMemory:
        return LF_ERROR_OUT_OF_MEMORY;
    case Errc::DeviceLost:
        return LF_ERROR_DEVICE;
    case Errc::Unsupported:
        return LF_ERROR_UNSUPPORTED;
    case Errc::Internal:
        return LF_ERROR_INTERNAL;
    }
    return LF_ERROR_INTERNAL;
}

lf_result report(const Log& log, lf_result result, const std::string& message) {
    lastError = message;
    log(LF_LOG_ERROR, message);
    return result;
}

void requireSize(std::uint32_t size, std::size_t versionOneSize, const char* structName) {
    if (size < versionOneSize || size > kMaxStructSize)
        throw AbiError{LF_ERROR_STRUCT_SIZE, std::string(structName) + ".size is " + std::to_string(size) +
                                                 ", expected sizeof(" + structName +
                                                 ") = " + std::to_string(versionOneSize)};
}

lf_node_T& requireNode(lf_node node) {
    if (!node)
        throw AbiError{LF_ERROR_INVALID_HANDLE, "the node handle is NULL"};
    if (node->magic != kNodeMagic || !node->node)
        throw AbiError{LF_ERROR_INVALID_HANDLE, "the node handle is not a live lf_node"};
    return *node;
}

lf_asset_T& requireAsset(lf_asset asset) {
    if (!asset)
        throw AbiError{LF_ERROR_INVALID_HANDLE, "the asset handle is NULL"};
    if (asset->magic != kAssetMagic)
        throw AbiError{LF_ERROR_INVALID_HANDLE, "the asset handle is not an lf_asset"};
    if (!asset->owner || !asset->asset)
        throw AbiError{LF_ERROR_INVALID_HANDLE, "the asset's node was destroyed"};
    return *asset;
}

lf_runner_T& requireRunner(lf_runner runner) {
    if (!runner)
        throw AbiError{LF_ERROR_INVALID_HANDLE, "the runner handle is NULL"};
    if (runner->magic != kRunnerMagic || !runner->runner)
        throw AbiError{LF_ERROR_INVALID_HANDLE, "the runner handle is not a live lf_runner"};
    return *runner;
}

glm::mat4 matrixFrom(const float values[16]) {
    glm::mat4 m;
    std::memcpy(&m[0][0], values, sizeof(float) * 16);
    return m;
}

} // namespace lf::capi

extern "C" {

uint32_t lf_abi_version(void) {
    return LF_ABI_VERSION;
}

const char* lf_last_error_message(void) {
    return lf::capi::lastError.c_str();
}

const char* lf_result_name(lf_result result) {
    switch (result) {
    case LF_SUCCESS:
        return "LF_SUCCESS";
    case LF_INCOMPLETE:
        return "LF_INCOMPLETE";
    case LF_ERROR_NULL_ARGUMENT:
        return "LF_ERROR_NULL_ARGUMENT";
    case LF_ERROR_INVALID_HANDLE:
        return "LF_ERROR_INVALID_HANDLE";
    case LF_ERROR_STRUCT_SIZE:
        return "LF_ERROR_STRUCT_SIZE";
    case LF_ERROR_INVALID_VALUE:
        return "LF_ERROR_INVALID_VALUE";
    case LF_ERROR_MISSING_RESOURCE:
        return "LF_ERROR_MISSING_RESOURCE";
    case LF_ERROR_ASSET:
        return "LF_ERROR_ASSET";
    case LF_ERROR_DEVICE:
        return "LF_ERROR_DEVICE";
    case LF_ERROR_NOT_COMPILED:
        return "LF_ERROR_NOT_COMPILED";
    case LF_ERROR_OUT_OF_MEMORY:
        return "LF_ERROR_OUT_OF_MEMORY";
    case LF_ERROR_INTERNAL:
        return "LF_ERROR_INTERNAL";
    case LF_ERROR_UNSUPPORTED:
        return "LF_ERROR_UNSUPPORTED";
    }
    return "unknown lf_result";
}

} // extern "C"
