# SPDX-License-Identifier: MIT
# ctest embedded_firmware: build the bare-metal Cortex-M4F image of tests/embedded/firmware with
# cmake/arm-none-eabi.cmake, refuse heap and exception machinery in it, report its size and stack.
#
#   cmake -DSOURCE_DIR=<aug> -DBINARY_DIR=<dir (the image is built in <dir>/firmware)> -DEIGEN_INCLUDE_DIR=<dir> -DARM_CXX=<g++>
#         -DARM_NM=<nm> -DARM_SIZE=<size> -DARM_OBJDUMP=<objdump> [-DARM_CXXFILT=<c++filt>]
#         -P check_firmware.cmake
#
# Fails when the image references (defined or undefined) malloc/free/calloc/realloc (or newlib's
# _r variants, sbrk), operator new/delete, or C++ exception support (__cxa_throw and friends,
# personality routines, _Unwind_*, libstdc++'s __throw_* helpers); and when a per-sample step
# reaches software double-precision arithmetic (__aeabi_d*, __aeabi_f2d, ...: the FPv4-SP FPU
# is single precision, so a stray double literal in a header costs a library call per use).
# Stack: per-function frames from the compiler's -fstack-usage (.su) files, and the worst path
# from each entry point through the call graph of -fcallgraph-info (.ci). Library functions
# (newlib libm/libc, libgcc) have no .su: their frames are estimated from the image's disassembly
# (every push/vpush/sub sp in the function summed: an upper bound).
cmake_minimum_required(VERSION 3.16)

# ARM_CXXFILT (optional) demangles the names of the stack paths.
foreach(v SOURCE_DIR BINARY_DIR EIGEN_INCLUDE_DIR ARM_CXX ARM_NM ARM_SIZE ARM_OBJDUMP)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check_firmware.cmake: -D${v}=... is required")
  endif()
endforeach()

# --- 0. the toolchain is complete (Debian ships libstdc++ for arm-none-eabi separately) --------
file(WRITE ${BINARY_DIR}/probe/probe.cpp "#include <cmath>\n#include <limits>\n")
execute_process(COMMAND ${ARM_CXX} -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
                        -fsyntax-only ${BINARY_DIR}/probe/probe.cpp
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${ARM_CXX} has no C++ standard library headers (${err}).\n"
                      "Install the Debian package libstdc++-arm-none-eabi-newlib "
                      "(scripts/install-deps.sh --embedded must list it).")
endif()

# --- 1. configure and build the image in a fresh sub-build ---------------------------------------
set(fw_dir ${BINARY_DIR}/firmware)
file(REMOVE_RECURSE ${fw_dir})  # fresh: no stale .su/.ci, no cached compiler of another toolchain
foreach(e CFLAGS CXXFLAGS LDFLAGS CPPFLAGS CC CXX)  # the host build's environment stays out
  unset(ENV{${e}})
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/embedded/firmware -B ${fw_dir}
                        -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/arm-none-eabi.cmake
                        -DCMAKE_BUILD_TYPE=Release -DAUG_SOURCE_DIR=${SOURCE_DIR}
                        -DAUG_EIGEN_INCLUDE_DIR=${EIGEN_INCLUDE_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the firmware failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${fw_dir} --parallel 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the firmware failed:\n${out}\n${err}")
endif()
set(image ${fw_dir}/aug_firmware.elf)
if(NOT EXISTS ${image})
  message(FATAL_ERROR "no image at ${image}")
endif()
message(STATUS "image: ${image}")

# --- 2. no heap, no exceptions --------------------------------------------------------------------
execute_process(COMMAND ${ARM_NM} ${image} RESULT_VARIABLE rc OUTPUT_VARIABLE nm_out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${ARM_NM} failed: ${err}")
endif()
set(forbidden_re
    "^(malloc|free|calloc|realloc|memalign|aligned_alloc|_malloc_r|_free_r|_calloc_r|_realloc_r"
    "|_memalign_r|sbrk|_sbrk|_sbrk_r"
    "|_Zn[wa].*|_Zd[la]Pv.*"
    "|__cxa_throw|__cxa_allocate_exception|__cxa_free_exception|__cxa_begin_catch"
    "|__cxa_end_catch|__cxa_rethrow|__cxa_call_unexpected|__cxa_get_exception_ptr"
    "|__gxx_personality_.*|_Unwind_.*|__aeabi_unwind_cpp_pr[0-9]|_ZSt[0-9]+__throw_.*)$")
string(CONCAT forbidden_re ${forbidden_re})
string(REPLACE "\n" ";" nm_lines "${nm_out}")
set(bad "")
set(symbol_count 0)
foreach(line IN LISTS nm_lines)
  if(line MATCHES "([^ \t]+)$")
    set(sym ${CMAKE_MATCH_1})
    math(EXPR symbol_count "${symbol_count} + 1")
    if(sym MATCHES "${forbidden_re}")
      list(APPEND bad "${line}")
    endif()
  endif()
endforeach()
if(bad)
  string(REPLACE ";" "\n  " bad_text "${bad}")
  message(FATAL_ERROR "the image references heap or exception machinery:\n  ${bad_text}\n"
                      "(see ${fw_dir}/aug_firmware.map for who pulls them in)")
endif()
message(STATUS "symbols: ${symbol_count}; none is heap (malloc/free/new/delete) or exception "
               "machinery (__cxa_*, personality, _Unwind_*)")

# --- 3. size ----------------------------------------------------------------------------------------
execute_process(COMMAND ${ARM_SIZE} ${image} OUTPUT_VARIABLE size_out)
message(STATUS "arm-none-eabi-size:\n${size_out}")
string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" m "${size_out}")
set(text ${CMAKE_MATCH_1})
set(data ${CMAKE_MATCH_2})
set(bss ${CMAKE_MATCH_3})
math(EXPR flash "${text} + ${data}")
math(EXPR ram "${data} + ${bss}")
message(STATUS "flash (text + data): ${flash} bytes; static RAM (data + bss): ${ram} bytes "
               "(+ the stack)")
execute_process(COMMAND ${ARM_NM} -S -C ${image} OUTPUT_VARIABLE nm_sized)
string(REPLACE "\n" ";" nm_sized "${nm_sized}")
foreach(line IN LISTS nm_sized)
  if(line MATCHES "^[0-9a-f]+ ([0-9a-f]+) [bBdD] \\(anonymous namespace\\)::(g_[a-z_]+)$")
    math(EXPR bytes "0x${CMAKE_MATCH_1}")
    message(STATUS "  object ${CMAKE_MATCH_2}: ${bytes} bytes")
  endif()
endforeach()

# --- 3b. flash per structure ----------------------------------------------------------------------
# The same image built with one structure (aug_firmware_only_<structure>) or none (the baseline:
# start-up code, the main loop, newlib's start-up pieces); from each link map, the bytes placed in
# flash (.text, .rodata) by firmware.cpp (the structure's code: the library is header-only, so
# all of it is compiled there) and by the C library (libm, libc, libgcc archive members).
function(flash_by_origin map out_code out_lib)
  file(STRINGS ${map} lines)
  set(code 0)
  set(lib 0)
  set(in_map FALSE)
  set(pending FALSE)  # a long section name: its address, size and file are on the next line
  foreach(line IN LISTS lines)
    set(origin "")
    if(line MATCHES "^Linker script and memory map")
      set(in_map TRUE)
    elseif(NOT in_map)
    elseif(line MATCHES "^ \\.(text|rodata)[^ ]*( |$)")
      set(pending TRUE)
      if(line MATCHES " +0x[0-9a-f]+ +0x([0-9a-f]+) (.+)$")
        set(size_hex ${CMAKE_MATCH_1})
        set(origin "${CMAKE_MATCH_2}")
        set(pending FALSE)
      endif()
    elseif(pending AND line MATCHES "^ +0x[0-9a-f]+ +0x([0-9a-f]+) (.+)$")
      set(size_hex ${CMAKE_MATCH_1})
      set(origin "${CMAKE_MATCH_2}")
      set(pending FALSE)
    else()
      set(pending FALSE)
    endif()
    if(origin)
      math(EXPR bytes "0x${size_hex}")
      if(origin MATCHES "firmware\\.cpp\\.obj$")
        math(EXPR code "${code} + ${bytes}")
      elseif(origin MATCHES "\\.a\\(")
        math(EXPR lib "${lib} + ${bytes}")
      endif()
    endif()
  endforeach()
  set(${out_code} ${code} PARENT_SCOPE)
  set(${out_lib} ${lib} PARENT_SCOPE)
endfunction()

foreach(variant none single_loop cascade)
  set(vmap ${fw_dir}/aug_firmware_only_${variant}.map)
  if(NOT EXISTS ${vmap})
    message(FATAL_ERROR "no link map ${vmap} (the aug_firmware_only_${variant} image)")
  endif()
  flash_by_origin(${vmap} code_${variant} lib_${variant})
endforeach()
message(STATUS "flash per structure (.text + .rodata, images with one structure and no EKF, "
               "minus the image with none: ${code_none} B firmware.cpp + ${lib_none} B C library):")
foreach(variant single_loop cascade)
  math(EXPR own "${code_${variant}} - ${code_none}")
  math(EXPR clib "${lib_${variant}} - ${lib_none}")
  math(EXPR both "${own} + ${clib}")
  message(STATUS "  ${variant}: ${own} B its own code (aug headers compiled in firmware.cpp) "
                 "+ ${clib} B of C library it pulls in (libm sinf/cosf/atan2f, libgcc) = ${both} B")
  if(own LESS 1000)
    message(FATAL_ERROR "the ${variant} image holds only ${own} B more code than the empty one: "
                        "is AUG_FW_ONLY_${variant} honoured by firmware.cpp?")
  endif()
endforeach()

# --- 4. stack: per-function frames (.su) --------------------------------------------------------
file(GLOB_RECURSE su_files ${fw_dir}/*.su)
if(NOT su_files)
  message(FATAL_ERROR "no .su files under ${fw_dir} (is -fstack-usage set?)")
endif()
set(max_bytes -1)
set(dynamic "")
set(update_lines "")
foreach(f IN LISTS su_files)
  file(STRINGS ${f} lines)
  foreach(line IN LISTS lines)
    # <file>:<line>:<col>:<function>\t<bytes>\t<static|dynamic|dynamic,bounded>
    if(line MATCHES "^(.*)\t([0-9]+)\t([a-z,]+)$")
      set(where "${CMAKE_MATCH_1}")
      set(bytes ${CMAKE_MATCH_2})
      if(NOT CMAKE_MATCH_3 STREQUAL "static")
        list(APPEND dynamic "${where} (${CMAKE_MATCH_3})")
      endif()
      string(REGEX REPLACE "^.*/" "" short "${where}")
      if(bytes GREATER max_bytes)
        set(max_bytes ${bytes})
        set(max_where "${short}")
      endif()
      if(short MATCHES "::update\\(|::predict\\(|::correct\\(|aug_fw_.*_step")
        list(APPEND update_lines "${bytes} bytes  ${short}")
      endif()
    endif()
  endforeach()
endforeach()
message(STATUS "largest frame (.su): ${max_bytes} bytes  ${max_where}")
message(STATUS "update/predict/correct frames (.su, own frame only; inlined callees included):")
foreach(l IN LISTS update_lines)
  message(STATUS "  ${l}")
endforeach()
if(dynamic)
  string(REPLACE ";" "\n  " dyn_text "${dynamic}")
  message(FATAL_ERROR "functions with a dynamic stack frame (alloca / VLA):\n  ${dyn_text}")
endif()

# --- 5. stack: worst path through the call graph (.ci + disassembly for libraries) -------------
file(GLOB_RECURSE ci_files ${fw_dir}/*.ci)
foreach(f IN LISTS ci_files)
  file(STRINGS ${f} lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "^node: { title: \"([^\"]*)\" label: \"([^\"]*)\"")
      set(label "${CMAKE_MATCH_2}")
      string(REGEX REPLACE "^.*:" "" sym "${CMAKE_MATCH_1}")
      if(label MATCHES "\\\\n([0-9]+) bytes \\(")
        set_property(GLOBAL PROPERTY "frame:${sym}" ${CMAKE_MATCH_1})
        set_property(GLOBAL PROPERTY "source:${sym}" su)
      endif()
    elseif(line MATCHES "^edge: { sourcename: \"([^\"]*)\" targetname: \"([^\"]*)\"")
      set(to "${CMAKE_MATCH_2}")
      string(REGEX REPLACE "^.*:" "" from "${CMAKE_MATCH_1}")
      string(REGEX REPLACE "^.*:" "" to "${to}")
      set_property(GLOBAL APPEND PROPERTY "calls:${from}" "${to}")
    endif()
  endforeach()
endforeach()

# From the disassembly of the linked image: the frames of library functions (no .su), and the
# calls of every function.
execute_process(COMMAND ${ARM_OBJDUMP} -d --no-show-raw-insn ${image} OUTPUT_VARIABLE dis)
string(REPLACE ";" "," dis "${dis}")
string(REPLACE "\n" ";" dis "${dis}")
set(fn "")
foreach(line IN LISTS dis)
  if(line MATCHES "^[0-9a-f]+ <([^>]+)>:$")
    set(fn "${CMAKE_MATCH_1}")
    # Compiler-reported frames are kept; calls are taken from the instructions too, since .ci
    # graphs are built before libcalls (__aeabi_*, memcpy) are emitted.
    get_property(known GLOBAL PROPERTY "source:${fn}")
    if(NOT known)
      set_property(GLOBAL PROPERTY "frame:${fn}" 0)
      set_property(GLOBAL PROPERTY "source:${fn}" objdump)
    endif()
  elseif(fn AND line MATCHES "^ +[0-9a-f]+:\t([a-z.]+)\t(.*)$")
    set(op ${CMAKE_MATCH_1})
    set(args "${CMAKE_MATCH_2}")
    set(add 0)
    if(op MATCHES "^push" OR (op MATCHES "^stmdb" AND args MATCHES "^sp!"))
      string(REGEX MATCHALL "(r[0-9]+|sl|fp|ip|lr)" regs "${args}")
      list(LENGTH regs n)
      math(EXPR add "4 * ${n}")
    elseif(op MATCHES "^vpush")
      if(args MATCHES "([ds])([0-9]+)-[ds]([0-9]+)")
        math(EXPR n "${CMAKE_MATCH_3} - ${CMAKE_MATCH_2} + 1")
      else()
        string(REGEX MATCHALL "[ds][0-9]+" regs "${args}")
        list(LENGTH regs n)
      endif()
      set(w 4)
      if(args MATCHES "d[0-9]")
        set(w 8)
      endif()
      math(EXPR add "${w} * ${n}")
    elseif(op MATCHES "^sub" AND args MATCHES "^sp, (sp, )?#([0-9]+)")
      set(add ${CMAKE_MATCH_2})
    elseif(op MATCHES "^b(l|eq|ne|cs|cc|hs|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)?(\\.[wn])?$"
           AND args MATCHES "<([^>+]+)>$")  # a call, or a (conditional) tail call
      if(NOT CMAKE_MATCH_1 STREQUAL fn)
        set_property(GLOBAL APPEND PROPERTY "calls:${fn}" "${CMAKE_MATCH_1}")
      endif()
    elseif(op MATCHES "^blx$" AND NOT args MATCHES "<")
      set_property(GLOBAL APPEND PROPERTY "calls:${fn}" "__indirect_call")
    endif()
    if(add GREATER 0 AND NOT known)
      get_property(fr GLOBAL PROPERTY "frame:${fn}")
      math(EXPR fr "${fr} + ${add}")
      set_property(GLOBAL PROPERTY "frame:${fn}" ${fr})
    endif()
  endif()
endforeach()

# worst_path(<sym>): sets global properties "worst:<sym>" (bytes) and "path:<sym>" (list).
function(worst_path sym)
  get_property(done GLOBAL PROPERTY "worst:${sym}" SET)
  if(done)
    return()
  endif()
  get_property(visiting GLOBAL PROPERTY "visiting:${sym}")
  if(visiting)
    set_property(GLOBAL APPEND PROPERTY recursion "${sym}")
    return()
  endif()
  set_property(GLOBAL PROPERTY "visiting:${sym}" 1)
  get_property(frame GLOBAL PROPERTY "frame:${sym}")
  get_property(source GLOBAL PROPERTY "source:${sym}")
  if(NOT source)
    set(frame 0)
    set_property(GLOBAL APPEND PROPERTY unresolved "${sym}")
  endif()
  get_property(callees GLOBAL PROPERTY "calls:${sym}")
  if(callees)
    list(REMOVE_DUPLICATES callees)
  endif()
  set(best 0)
  set(best_path "")
  foreach(c IN LISTS callees)
    worst_path("${c}")
    get_property(w GLOBAL PROPERTY "worst:${c}")
    if(w AND w GREATER best)
      set(best ${w})
      get_property(best_path GLOBAL PROPERTY "path:${c}")
    endif()
  endforeach()
  math(EXPR total "${frame} + ${best}")
  set_property(GLOBAL PROPERTY "worst:${sym}" ${total})
  set_property(GLOBAL PROPERTY "path:${sym}" "${sym}(${frame}${source})" ${best_path})
  set_property(GLOBAL PROPERTY "visiting:${sym}" 0)
endfunction()

# Reset_Handler's one indirect call is the static-constructor loop (.init_array).
foreach(line IN LISTS dis)
  if(line MATCHES "^[0-9a-f]+ <(_GLOBAL__sub_I_[^>]+)>:$")
    set_property(GLOBAL APPEND PROPERTY "calls:__indirect_call" "${CMAKE_MATCH_1}")
    set_property(GLOBAL PROPERTY "source:__indirect_call" init_array)
    set_property(GLOBAL PROPERTY "frame:__indirect_call" 0)
  endif()
endforeach()

message(STATUS "worst stack path per entry point (call graph; su = compiler, objdump = estimate "
               "from the library's instructions, an upper bound):")
foreach(root aug_fw_cascade_step aug_fw_single_loop_step aug_fw_ekf_step aug_fw_start_cascade
             aug_fw_start_single_loop aug_fw_start_ekf main Reset_Handler SysTick_Handler)
  worst_path(${root})
  get_property(w GLOBAL PROPERTY "worst:${root}")
  get_property(p GLOBAL PROPERTY "path:${root}")
  set(shown "")
  foreach(step IN LISTS p)
    string(REGEX MATCH "^(.*)\\(([0-9]+)(su|objdump|init_array)\\)$" m "${step}")
    set(name "${CMAKE_MATCH_1}")
    set(note "${CMAKE_MATCH_2} B, ${CMAKE_MATCH_3}")
    if(ARM_CXXFILT AND name MATCHES "^_Z")
      execute_process(COMMAND ${ARM_CXXFILT} -p "${name}" OUTPUT_VARIABLE name
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
    endif()
    string(APPEND shown "\n       ${note}: ${name}")
  endforeach()
  message(STATUS "  ${root}: ${w} bytes${shown}")
endforeach()
# The targets: creating each float structure in place <= 1.5 KB of stack, one control
# update <= 1 KB (worst path, newlib's large-argument sinf reduction included); the EKF's
# in-place start-up is held to the same 1.5 KB.
set(over "")
foreach(limit aug_fw_start_cascade:1536 aug_fw_start_single_loop:1536 aug_fw_start_ekf:1536
              aug_fw_cascade_step:1024 aug_fw_single_loop_step:1024)
  string(REPLACE ":" ";" limit "${limit}")
  list(GET limit 0 root)
  list(GET limit 1 bytes)
  get_property(w GLOBAL PROPERTY "worst:${root}")
  if(w GREATER bytes)
    list(APPEND over "${root}: ${w} B > ${bytes} B")
  endif()
endforeach()
if(over)
  string(REPLACE ";" "\n  " over "${over}")
  message(FATAL_ERROR "stack over its target:\n  ${over}")
endif()
message(STATUS "stack targets met: start-up <= 1536 B (each structure, the EKF), control update <= 1024 B per structure")
# reach(<sym>): every function reachable from <sym>, into the global property "reached".
function(reach sym)
  get_property(r GLOBAL PROPERTY reached)
  if("${sym}" IN_LIST r)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY reached "${sym}")
  get_property(callees GLOBAL PROPERTY "calls:${sym}")
  foreach(c IN LISTS callees)
    reach("${c}")
  endforeach()
endfunction()
reach(aug_fw_cascade_step)
reach(aug_fw_single_loop_step)
reach(aug_fw_ekf_step)
get_property(reached GLOBAL PROPERTY reached)
set(soft_double "")
foreach(f IN LISTS reached)
  if(f MATCHES "^__(aeabi_(d[a-z0-9]+|[fiul]+2d|l2d|ul2d)|(add|sub|mul|div|extendsf|truncdf)[a-z]*df[0-9])$")
    list(APPEND soft_double "${f}")
  endif()
endforeach()
if(soft_double)
  string(REPLACE ";" ", " soft_double "${soft_double}")
  message(FATAL_ERROR "the per-sample steps reach software double arithmetic: ${soft_double}")
endif()
list(LENGTH reached n_reached)
message(STATUS "per-sample steps reach ${n_reached} functions, none of them software double")

get_property(unresolved GLOBAL PROPERTY unresolved)
get_property(recursion GLOBAL PROPERTY recursion)
if(unresolved)
  list(REMOVE_DUPLICATES unresolved)
  message(STATUS "callees without a frame size (counted as 0): ${unresolved}")
endif()
if(recursion)
  list(REMOVE_DUPLICATES recursion)
  message(STATUS "recursion (each counted once): ${recursion}")
endif()
