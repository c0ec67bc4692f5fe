#pragma once
// CPU time consumed by this process, every thread included. What `lightfield bench focus` reports beside
// the GPU timestamps: lavapipe runs its shaders on threads of the calling process, so on a CPU device the
// process' CPU time is the work a render costs, and other processes on a shared machine move it far less
// than they move the wall-clock span the timestamps measure (docs/cli.md "bench focus").
namespace lf {

// Milliseconds of user + system CPU time of the whole process since it started; NaN where the platform
// does not say.
double processCpuMilliseconds();

} // namespace lf
