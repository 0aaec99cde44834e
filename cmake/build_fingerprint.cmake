# The build fingerprint workers advertise and coordinators match (common/util/build_info.h.in),
# computed at build time, every build (a script run by the cgnp_build_info target):
#   cmake -DSOURCE_DIR=... -DTEMPLATE=... -DOUTPUT=... -DTOOLCHAIN="..." -DFLAGS="..."
#         -P build_fingerprint.cmake
# It identifies what decides an evaluation's result: a SHA-256 of the evaluator's sources
# (every .cc, .h, .proto and .in file below kEvaluatorDirs, by path and content), of TOOLCHAIN (compiler and its
# version, build type, the libraries' versions, the processor: shown in the fingerprint) and
# of FLAGS (the compile flags and options every file gets: hashed only), so a
# host build and an image build of the same sources agree, and a change of docs, configs,
# the coordinator or the tests splits no fleet. The commit is written beside it, for logs
# only (without git: $ENV{CGNP_GIT_COMMIT} if it is hex, else unknown-commit; the image
# keeps its commit in a label and in its environment instead, so that a new commit of the
# same sources rebuilds nothing). OUTPUT is rewritten only when its text changes, so nothing recompiles
# otherwise.
set(kEvaluatorDirs common/cgnp common/task common/proto common/util worker/sim worker/scenarios)

set(files "")
foreach(dir IN LISTS kEvaluatorDirs)
  file(GLOB_RECURSE found RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/${dir}/*.cc" "${SOURCE_DIR}/${dir}/*.h"
       "${SOURCE_DIR}/${dir}/*.proto" "${SOURCE_DIR}/${dir}/*.in")
  list(APPEND files ${found})
endforeach()
list(SORT files)
set(manifest "${TOOLCHAIN}\n${FLAGS}\n")
foreach(file IN LISTS files)
  file(SHA256 "${SOURCE_DIR}/${file}" digest)
  string(APPEND manifest "${file} ${digest}\n")
endforeach()
string(SHA256 digest "${manifest}")
string(SUBSTRING "${digest}" 0 16 CGNP_EVALUATOR_HASH)

execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE CGNP_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CGNP_GIT_COMMIT AND "$ENV{CGNP_GIT_COMMIT}" MATCHES "^[0-9a-f]+$")
  set(CGNP_GIT_COMMIT "$ENV{CGNP_GIT_COMMIT}")   # a build from a tarball or a copy
endif()
if(NOT CGNP_GIT_COMMIT)
  set(CGNP_GIT_COMMIT "unknown-commit")   # an image: .dockerignore drops .git
endif()
set(CGNP_TOOLCHAIN "${TOOLCHAIN}")
configure_file("${TEMPLATE}" "${OUTPUT}.new" @ONLY)
execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${OUTPUT}.new" "${OUTPUT}")
file(REMOVE "${OUTPUT}.new")
