// The C ABI of the node's temporal settings, the prior's and the colour history's (lf_temporal_settings <->
// lf::node::TemporalSettings).
#include "CApi/Handles.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

using namespace lf;
using namespace lf::capi;

namespace {

lf_temporal_settings toC(const node::TemporalSettings& t) {
    lf_temporal_settings c{};
    c.size = sizeof(c);
    c.steps = std::uint32_t(t.steps);
    c.iterations = std::uint32_t(t.iterations);
    c.follow_steps = std::uint32_t(t.followSteps);
    c.cut_distance = t.cutDistance;
    c.cut_angle = t.cutAngle;
    c.history_current_weight = t.historyCurrentWeight;
    c.history_depth_tolerance = t.historyDepthTolerance;
    c.history_clamp_margin = t.historyClampMargin;
    c.refresh_period = std::uint32_t(t.refreshPeriod);
    c.scan_period = std::uint32_t(t.scanPeriod);
    return c;
}

// Counts beyond int's range are refused here; the node validates every range itself (lf::Error naming it).
int count(std::uint32_t value, const char* field) {
    if (value > 1024u)
        throw AbiError{LF_ERROR_INVALID_VALUE,
                       std::string("lf_temporal_settings.") + field + " is " + std::to_string(value)};
    return int(value);
}

// Version 1 ended with history_clamp_margin.
constexpr std::size_t kVersionOneSize = offsetof(lf_temporal_settings, refresh_period);

} // namespace

extern "C" {

lf_result lf_node_get_temporal(lf_node node, lf_temporal_settings* settings) {
    const Log log = node && node->magic == kNodeMagic ? node->log : Log{};
    return guarded(log, "lf_node_get_temporal", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(settings, "lf_temporal_settings", kVersionOneSize);
        // An older caller's struct ends earlier (version 1 before refresh_period, 2 before scan_period): only
        // its own bytes are written.
        const lf_temporal_settings all = toC(n.node->settings().temporal);
        const std::uint32_t size = std::min<std::uint32_t>(settings->size, sizeof(all));
        std::memcpy(settings, &all, size);
        settings->size = size;
        return LF_SUCCESS;
    });
}

lf_result lf_node_set_temporal(lf_node node, const lf_temporal_settings* settings) {
    const Log log = node && node->magic == kNodeMagic ? node->log : Log{};
    return guarded(log, "lf_node_set_temporal", [&] {
        lf_node_T& n = requireNode(node);
        requireStruct(settings, "lf_temporal_settings", kVersionOneSize);
        node::NodeSettings next = n.node->settings();
        next.temporal.steps = count(settings->steps, "steps");
        next.temporal.iterations = count(settings->iterations, "iterations");
        next.temporal.followSteps = count(settings->follow_steps, "follow_steps");
        next.temporal.cutDistance = settings->cut_distance;
        next.temporal.cutAngle = settings->cut_angle;
        next.temporal.historyCurrentWeight = settings->history_current_weight;
        next.temporal.historyDepthTolerance = settings->history_depth_tolerance;
        next.temporal.historyClampMargin = settings->history_clamp_margin;
        if (holdsMember(settings->size, offsetof(lf_temporal_settings, refresh_period),
                        sizeof(settings->refresh_period)))
            next.temporal.refreshPeriod = count(settings->refresh_period, "refresh_period");
        if (holdsMember(settings->size, offsetof(lf_temporal_settings, scan_period),
                        sizeof(settings->scan_period)))
            next.temporal.scanPeriod = count(settings->scan_period, "scan_period");
        n.node->setSettings(next); // validates every value (lf::Error naming the field)
        return LF_SUCCESS;
    });
}

} // extern "C"
