# lf_set_warnings(target): the project's warning set, errors when LF_WERROR is on.
function(lf_set_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                             $<$<BOOL:${LF_WERROR}>:-Werror>)
endfunction()
