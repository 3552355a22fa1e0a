# Regenerates rlvsim/version.h with the source tree's current `git describe`
# at every build (the custom target rlvsim_version runs this script):
#   cmake -DSOURCE_DIR=<tree> -DOUT=<version.h> -DPROJECT_VERSION=<x.y.z> -P git_version.cmake
# configure_file leaves OUT untouched when its text would not change, so a
# build whose version is the same recompiles nothing. (Taken once at configure
# time, the version went stale with every commit built in the same build tree.)
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE RLVSIM_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT RLVSIM_GIT_DESCRIBE)
  set(RLVSIM_GIT_DESCRIBE "unknown")
endif()
configure_file(${SOURCE_DIR}/cmake/version.h.in ${OUT} @ONLY)
