# Renderers: off-screen OpenGL through OSMesa (no display, no GPU, never libEGL), MuJoCo's
# renderer with overlays, and video/PNG output through FFmpeg's libraries in process.
# Nothing in src/ or scenarios/ links this library; the CLI and the tests do.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

add_library(swarmsense_renderers STATIC
  offscreen_context.cc
  flat_cylinder.cc
  render_style.cc
  sector_meshes.cc
  trails.cc
  overlays.cc
  annotations.cc
  episode_renderer.cc
  frame_schedule.cc
  video_writer.cc
  partial_files.cc
  png_writer.cc
  trial_recorder.cc
)
# OSMesa is loaded with dlopen when a renderer first needs it (offscreen_context.cc), so that
# commands that never render do not carry Mesa and LLVM: only its headers are used here.
target_include_directories(swarmsense_renderers PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(swarmsense_renderers
  PUBLIC swarmsense_core
  PRIVATE PkgConfig::FFMPEG ${CMAKE_DL_LIBS})

# The test binary (tests/CMakeLists.txt globs tests/renderers/*_test.cc into it) needs this
# library and, for decoding the videos it checks, FFmpeg's headers.
if(TARGET swarmsense_tests)
  target_link_libraries(swarmsense_tests PRIVATE swarmsense_renderers PkgConfig::FFMPEG)
endif()
