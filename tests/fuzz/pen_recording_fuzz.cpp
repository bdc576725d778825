// libFuzzer harness: any bytes as a pen recording's files - cameras.json, frames.jsonl, sensors.jsonl
// and truth.jsonl, cut apart at lines "--" - read as a recording, and the first as a camera file.
#include "fuzz_input.hpp"
#include "input/pen/pen_recording.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const auto parts = airclay::fuzz::split_files(airclay::fuzz::as_text(data, size), 4);
  const char* names[] = {"cameras.json", "frames.jsonl", "sensors.jsonl", "truth.jsonl"};
  fs::create_directories(airclay::fuzz::scratch_folder() / "pen");
  for (std::size_t k = 0; k < parts.size(); ++k) airclay::fuzz::write_input(std::string("pen/") + names[k], parts[k]);
  airclay::fuzz::read_or_refuse([&] { airclay::read_pen_camera_file(airclay::fuzz::scratch_folder() / "pen" / names[0]); });
  airclay::fuzz::read_or_refuse([&] { airclay::read_pen_recording(airclay::fuzz::scratch_folder() / "pen"); });
  return 0;
}
