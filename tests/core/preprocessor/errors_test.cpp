// Every input fault a real data set can have: each must be a DataError naming the file (or the
// view folder) at fault, and no output file - not even a temporary - may remain.
#include "test_sets.h"

#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"
#include "synth/dataset_writer.h"

#include <gtest/gtest.h>

#include <fstream>

namespace btf::preprocess::test {
namespace {

class PreprocessorErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshDir();
    material_ = TinyMaterial(synth::Layout::kUbo2003, synth::ImageFormat::kJpeg);
  }
  fs::path In() const { return dir_ / "in"; }
  fs::path File(int view, int light) const {
    return In() / synth::DatasetFiles(material_)[static_cast<std::size_t>(view * 5 + light)];
  }
  // Runs the pipeline, expects a DataError whose file contains `fileMarker` and message
  // `messagePart`, and that the output folder stayed empty.
  void ExpectDataError(const std::string& fileMarker, const std::string& messagePart, std::uint64_t budget = 64 << 20) {
    PreprocessorConfig config = MakeConfig(Layout::kUbo2003, In(), dir_ / "out" / "set.tempBTF");
    config.reshape.memoryBudget = budget;
    try {
      RunPreprocessor(config, nullptr);
      ADD_FAILURE() << "no error";
    } catch (const DataError& error) {
      EXPECT_NE(error.File().find(fileMarker), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(messagePart), std::string::npos) << error.what();
    }
    EXPECT_TRUE(FilesUnder(dir_ / "out").empty()) << "output left behind";
    EXPECT_TRUE(FilesUnder(dir_ / "out" / "scratch").empty());
  }
  static void WriteBytes(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary) << bytes;
  }
  fs::path dir_;
  synth::Material material_;
};

TEST_F(PreprocessorErrors, MissingImage) {
  material_.defects.missing = {{2, 3}};
  WriteSet(material_, In());
  ExpectDataError(synth::ViewFolderName(material_.views[2]), "missing image");
}

TEST_F(PreprocessorErrors, DuplicateImage) {
  material_.defects.duplicates = {{1, 4}};
  WriteSet(material_, In());
  ExpectDataError(synth::ViewFolderName(material_.views[1]), "duplicate");
}

TEST_F(PreprocessorErrors, MixedImageSizes) {
  WriteSet(material_, In());
  const std::vector<std::byte> small(4 * 4 * 3, std::byte{100});
  image::Write(File(3, 2).string(), 4, 4, 3, image::PixelType::kU8, small);
  ExpectDataError(File(3, 2).filename().string(), "4x4");
}

TEST_F(PreprocessorErrors, MixedChannelCounts) {
  WriteSet(material_, In());
  const std::vector<std::byte> grey(8 * 8, std::byte{100});
  image::Write(File(0, 1).string(), 8, 8, 1, image::PixelType::kU8, grey);
  ExpectDataError(File(0, 1).filename().string(), "channels");
}

TEST_F(PreprocessorErrors, MixedImagesAlsoFailOutOfCore) {
  WriteSet(material_, In());
  const std::vector<std::byte> small(4 * 4 * 3, std::byte{100});
  image::Write(File(3, 4).string(), 4, 4, 3, image::PixelType::kU8, small);
  ExpectDataError(File(3, 4).filename().string(), "4x4", 2048);
}

TEST_F(PreprocessorErrors, CorruptImage) {
  WriteSet(material_, In());
  WriteBytes(File(1, 1), "this is no JPEG at all");
  ExpectDataError(File(1, 1).filename().string(), "");
}

TEST_F(PreprocessorErrors, TruncatedImage) {
  WriteSet(material_, In());
  const std::vector<std::byte> bytes = ReadAll(File(2, 2));
  std::string half(reinterpret_cast<const char*>(bytes.data()), bytes.size() / 2);
  WriteBytes(File(2, 2), half);
  ExpectDataError(File(2, 2).filename().string(), "");
}

TEST_F(PreprocessorErrors, FileNameThatDoesNotParse) {
  WriteSet(material_, In());
  const fs::path bad = In() / synth::ViewFolderName(material_.views[1]) / "00099 tl000 pl000 tv030.jpg";
  fs::copy_file(File(1, 0), bad);
  ExpectDataError("00099 tl000 pl000 tv030.jpg", "expected a name like");
}

TEST_F(PreprocessorErrors, StrayFileInAViewFolder) {
  WriteSet(material_, In());
  WriteBytes(In() / synth::ViewFolderName(material_.views[0]) / "notes.txt", "hello");
  ExpectDataError("notes.txt", "extension");
}

TEST_F(PreprocessorErrors, FolderThatIsNoView) {
  WriteSet(material_, In());
  fs::create_directories(In() / "thumbnails");
  ExpectDataError("thumbnails", "view folder");
}

TEST_F(PreprocessorErrors, FileInTheWrongViewFolder) {
  WriteSet(material_, In());
  // A light the target view lacks does not exist here, so the name's view must be what fails.
  const fs::path target = In() / synth::ViewFolderName(material_.views[2]) / File(1, 0).filename();
  fs::copy_file(File(1, 0), target);
  ExpectDataError(target.filename().string(), "folder of view");
}

TEST_F(PreprocessorErrors, EmptyFolder) {
  fs::create_directories(In());
  ExpectDataError(In().string(), "no view folders");
}

TEST_F(PreprocessorErrors, EmptyViewFolder) {
  WriteSet(material_, In());
  fs::create_directories(In() / "tv090_pv000");
  ExpectDataError("tv090_pv000", "no images");
}

TEST_F(PreprocessorErrors, MissingInputFolderIsAnIoError) {
  PreprocessorConfig config = MakeConfig(Layout::kUbo2003, In() / "nowhere", dir_ / "out" / "set.tempBTF");
  EXPECT_THROW(RunPreprocessor(config, nullptr), IoError);
  EXPECT_TRUE(FilesUnder(dir_ / "out").empty());
}

}  // namespace
}  // namespace btf::preprocess::test
