// The stroke-graph JSON (core/stroke_graph.h): read and validated, then written back and read
// again, which must give the same graph.
#include <celkit/core/stroke_graph.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] {
    const StrokeGraph g = read_stroke_graph(fuzz::input_file(data, size, "key.json"));
    const auto again = fuzz::input_file("", "again.json");
    write_stroke_graph(again, g);
    const StrokeGraph h = read_stroke_graph(again);
    if (h.strokes.size() != g.strokes.size() || h.nodes.size() != g.nodes.size()) __builtin_trap();
  });
  return 0;
}
