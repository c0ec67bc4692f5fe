// Template body of lf::capi::guarded (included by Handles.hpp).
#include "Core/Error.hpp"

#include <new>

namespace lf::capi {

template <typename Body>
lf_result guarded(const Log& log, const char* function, Body&& body) noexcept {
    try {
        return body();
    } catch (const AbiError& error) {
        return report(log, error.result, std::string(function) + ": " + error.message);
    } catch (const lf::Error& error) {
        return report(log, resultOf(error.category()), std::string(function) + ": " + error.what());
    } catch (const std::bad_alloc&) {
        return report(log, LF_ERROR_OUT_OF_MEMORY, std::string(function) + ": out of memory");
    } catch (const std::exception& error) {
        return report(log, LF_ERROR_INTERNAL, std::string(function) + ": " + error.what());
    } catch (...) {
        return report(log, LF_ERROR_INTERNAL, std::string(function) + ": unknown exception");
    }
}

} // namespace lf::capi
