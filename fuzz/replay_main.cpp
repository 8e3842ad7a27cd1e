// Corpus replay: feeds every file under the given directories to the harness's
// LLVMFuzzerTestOneInput (what libFuzzer does with a corpus, without libFuzzer), so that CI runs
// the seed corpus and every regression input with the normal compiler.
//   fuzz_scene_replay fuzz/corpus/scene fuzz/regressions/scene
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  long files = 0;
  for (int a = 1; a < argc; ++a) {
    if (!fs::exists(argv[a])) continue;
    std::vector<fs::path> paths;
    for (const auto& e : fs::recursive_directory_iterator(argv[a]))
      if (e.is_regular_file()) paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      std::ifstream in(p, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      ++files;
    }
  }
  std::printf("replayed %ld inputs\n", files);
  return files > 0 ? 0 : 1;
}
