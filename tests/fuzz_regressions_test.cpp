// Every input the fuzz targets were seeded with or once failed on (fuzz/seeds/, fuzz/regressions/)
// replayed through the targets' own entry points (fuzz/fuzz_entry.h) in every build: here an
// escaped exception fails the test, and the sanitizer build catches the rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entry.h"
#include "io/image_io.h"

namespace {

namespace fs = std::filesystem;
const fs::path kSource = CGW_SOURCE_DIR;

std::vector<unsigned char> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const std::vector<fs::path>& dirs) {
  std::vector<fs::path> out;
  for (const fs::path& d : dirs) {
    if (!fs::is_directory(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      if (e.is_regular_file()) out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FuzzRegressions, SceneLoaderInputsEndInASceneOrASceneError) {
  const auto files = files_in({kSource / "fuzz" / "regressions" / "scene_loader_fuzzer"});
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& f : files) {
    const std::vector<unsigned char> b = bytes_of(f);
    EXPECT_NO_THROW(cgw::fuzz::scene_input(b.data(), b.size(), kSource / "scenes")) << f;
  }
}

TEST(FuzzRegressions, ObjAndTextureInputsEndInAResultOrASceneError) {
  const auto files = files_in({kSource / "fuzz" / "regressions" / "obj_texture_fuzzer",
                               kSource / "fuzz" / "seeds" / "obj_texture"});
  ASSERT_GE(files.size(), 8u);
  for (const fs::path& f : files) {
    const std::vector<unsigned char> b = bytes_of(f);
    EXPECT_NO_THROW(cgw::fuzz::obj_texture_input(b.data(), b.size())) << f;
  }
}

// The OpenEXR file that made OpenEXR 3.1 allocate 1.8 GB is refused by its header's own numbers.
TEST(FuzzRegressions, ACorruptOpenExrHeaderIsRefusedBeforeOpenExrReadsIt) {
  const std::vector<unsigned char> b = bytes_of(
      kSource / "fuzz" / "regressions" / "obj_texture_fuzzer" / "exr_attribute_claims_1.8GB");
  const fs::path file = fs::temp_directory_path() / "cgw_corrupt.exr";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data() + 2),
             static_cast<std::streamsize>(b.size() - 2));
  const cgw::ImageHeader header = cgw::read_image_header(file);
  EXPECT_NE(header.error.find("a corrupt OpenEXR file: attribute "), std::string::npos)
      << header.error;
  EXPECT_NE(header.error.find(" claims "), std::string::npos) << header.error;
  fs::remove(file);
}

// The dictionary names every key the loader reads (fuzz/make_dictionary.py writes it).
TEST(FuzzRegressions, TheDictionaryHoldsEveryKeyOfTheSceneFormat) {
  std::ifstream dict_in(kSource / "fuzz" / "scene.dict");
  const std::string dict((std::istreambuf_iterator<char>(dict_in)),
                         std::istreambuf_iterator<char>());
  // Each `constexpr std::string_view kName = "name"` of the readers (no std::regex: GCC 12 under
  // the sanitizers warns inside it).
  const std::string marker = "constexpr std::string_view k";
  std::size_t keys = 0;
  for (const fs::path& f : files_in({kSource / "core" / "scene"})) {
    std::ifstream in(f);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at = text.find(marker); at != std::string::npos;
         at = text.find(marker, at + 1)) {
      const std::size_t open = text.find("= \"", at), close = text.find('"', open + 3);
      if (open == std::string::npos || close == std::string::npos || text.find('\n', at) < open)
        continue;
      const std::string word = text.substr(open + 3, close - open - 3);
      if (word.empty() ||
          word.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
        continue;
      ++keys;
      EXPECT_NE(dict.find("\"\\\"" + word + "\\\"\""), std::string::npos)
          << word << " (" << f.filename() << ") is missing: run fuzz/make_dictionary.py";
    }
  }
  EXPECT_GT(keys, 40u);
}

}  // namespace
