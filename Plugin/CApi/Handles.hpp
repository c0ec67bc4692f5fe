#pragma once
// What the C ABI's opaque handles are, and the guard every entry point runs its body in: C++ exceptions
// become result codes plus one log line, never cross the ABI.
#include "Core/Error.hpp"
#include "Node/LightFieldNode.hpp"
#include "Runner/HostlessRunner.hpp"
#include "lightfield/lightfield.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <set>
#include <string>

namespace lf::capi {

inline constexpr std::uint32_t kNodeMagic = 0x4c464e44;   // "LFND"
inline constexpr std::uint32_t kAssetMagic = 0x4c464153;  // "LFAS"
inline constexpr std::uint32_t kRunnerMagic = 0x4c465255; // "LFRU"

struct Log {
    lf_log_callback callback = nullptr;
    void* user = nullptr;
    void operator()(lf_log_level level, const std::string& message) const;
};

} // namespace lf::capi

struct lf_node_T {
    std::uint32_t magic = lf::capi::kNodeMagic;
    lf::capi::Log log;
    std::unique_ptr<lf::node::LightFieldNode> node;
    std::set<lf_asset> assets; // released with the node: their GPU data lives on its device
};

struct lf_asset_T {
    std::uint32_t magic = lf::capi::kAssetMagic;
    lf_node owner = nullptr; // null once the node was destroyed
    std::shared_ptr<lf::node::NodeAsset> asset;
};

struct lf_runner_T {
    std::uint32_t magic = lf::capi::kRunnerMagic;
    lf::capi::Log log;
    std::unique_ptr<lf::node::HostlessRunner> runner;
};

namespace lf::capi {

// An error of the ABI layer itself, with a code no lf::Errc has: a NULL pointer, a handle that is not one, a
// struct size, a declared resource not given, a node not compiled. Everything else is an lf::Error, whose
// category gives the code (resultOf).
struct AbiError {
    lf_result result;
    std::string message;
};

// The core's log messages (validation included) forwarded to a C callback; empty when there is none.
gpu::LogCallback forwardLog(const Log& log);

// Records the calling thread's latest error and logs it.
lf_result report(const Log& log, lf_result result, const std::string& message);

// The result code of an lf::Error's category: the one place the C ABI maps them.
lf_result resultOf(Errc category);

// Runs `body` (which returns lf_result), turning AbiError, lf::Error (by its category) and other exceptions
// (std::bad_alloc: out of memory; anything else: internal) into results.
template <typename Body>
lf_result guarded(const Log& log, const char* function, Body&& body) noexcept;

// Validation helpers; each throws AbiError.
void requireSize(std::uint32_t size, std::size_t versionOneSize, const char* structName);
// `versionOneSize`: the size of the struct's first version (later versions append members; a caller built
// against an older header passes its smaller size).
template <typename T>
void requireStruct(const T* value, const char* structName, std::size_t versionOneSize = sizeof(T)) {
    if (!value)
        throw AbiError{LF_ERROR_NULL_ARGUMENT, std::string(structName) + " pointer is NULL"};
    requireSize(value->size, versionOneSize, structName);
}
// Whether a caller's struct of `size` bytes holds the member at `offset` (appended in a later version).
inline bool holdsMember(std::uint32_t size, std::size_t offset, std::size_t memberSize) {
    return size >= offset + memberSize;
}
lf_node_T& requireNode(lf_node node);
lf_asset_T& requireAsset(lf_asset asset);
lf_runner_T& requireRunner(lf_runner runner);

glm::mat4 matrixFrom(const float values[16]);

} // namespace lf::capi

#include "CApi/Guarded.inl"
