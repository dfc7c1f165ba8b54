// dacrt-render: path-traces a scene with a DACRT method (or Embree) and writes an EXR, a PNG preview and JSON
// statistics; --sweep tabulates error against time. The service of the next issue calls the same render().

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/interrupt.h"
#include "cli/render_command.h"
#include "cli/render_options.h"
#include "output/render_output.h"
#include "image/image.h"
#include "render/renderer.h"
#include "scene/triangle_mesh.h"

int main(int argc, char** argv) {
  using namespace dacrt;
  using namespace dacrt::cli;
  const std::vector<std::string> args(argv + 1, argv + argc);
  RenderOptions options;
  try {
    options = parse_render_options(args);
    if (options.help) {
      std::fputs(render_usage().c_str(), stdout);
      return 0;
    }
    if (options.version) {
      std::printf("dacrt-render %s\n", output::dacrt_version().c_str());
      return 0;
    }
    check_paths(options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "dacrt-render: %s\n(dacrt-render --help lists the options)\n", e.what());
    return 2;
  }

  install_interrupt_handler();
  options.settings.cancel = interrupt_flag();  // every render of the run, the sweep's included
  try {
    return options.sweep.enabled ? run_sweep_command(options) : run_render(options);
  } catch (const RenderCancelled&) {
    std::fprintf(stderr, "\ndacrt-render: cancelled\n");
    return 130;
  } catch (const std::invalid_argument& e) {
    // What the scene loader or render() refuse about the job (an unknown scene name, a camera index the scene
    // lacks) is still an argument error.
    std::fprintf(stderr, "dacrt-render: %s\n", e.what());
    return 2;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "dacrt-render: scene error: %s\n", e.what());
    return 1;
  } catch (const ImageError& e) {
    std::fprintf(stderr, "dacrt-render: image error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dacrt-render: error: %s\n", e.what());
    return 1;
  }
}
