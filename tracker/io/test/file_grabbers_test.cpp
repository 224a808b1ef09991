// Video file and image sequence grabbers on files written by the test itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "temp_dir.hpp"
#include "vg/graph/graph.hpp"
#include "vg/io/io.hpp"

namespace vg::io {
namespace {

using graph::GraphOutcome;

// Collects the frames it receives (read after the graph has been joined).
class FrameSink final : public graph::Writer<Frame> {
 public:
  using Writer::Writer;
  std::vector<Frame> frames;

 protected:
  void write(const Frame& f) override { frames.push_back(f); }
};

// Runs grabber -> blocking queue -> sink to the end. `inspect` sees the grabber after the run,
// before the graph (which owns it) is destroyed.
graph::GraphResult drain(std::unique_ptr<FrameGrabber> grabber, std::vector<Frame>& out,
                         const std::function<void(const FrameGrabber&)>& inspect = {}) {
  graph::NodeManager m;
  auto& g = m.adopt(std::move(grabber));
  auto& q = m.make<graph::QueueBuffer<Frame>>("frames", graph::QueueOptions{.capacity = 4});
  auto& w = m.make<FrameSink>("sink");
  graph::connect(g.output, q);
  graph::connect(q, w.input);
  graph::GraphResult r = m.run();
  out = w.frames;
  if (inspect) inspect(g);
  return r;
}

cv::Mat colour_frame(int i) {
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(20, 20, 20));
  cv::circle(img, cv::Point(8 + 4 * i, 24), 5, cv::Scalar(255, 255, 255), cv::FILLED);
  return img;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SourceError& e) {
    return e.what();
  }
  return "";
}

// An MJPEG AVI of `count` 64x48 colour_frame()s at 30 fps.
bool write_clip(const std::string& path, int count) {
  cv::VideoWriter vw(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, cv::Size(64, 48));
  if (!vw.isOpened()) return false;
  for (int i = 0; i < count; ++i) vw.write(colour_frame(i));
  return true;
}

TEST(VideoFileGrabber, DeliversEveryFrameInGreyThenEnds) {
  test::TempDir dir;
  const std::string path = dir.file("clip.avi");
  ASSERT_TRUE(write_clip(path, 10));
  std::vector<Frame> frames;
  const auto r = drain(std::make_unique<VideoFileGrabber>(path), frames);
  EXPECT_EQ(r.outcome, GraphOutcome::Finished);
  ASSERT_EQ(frames.size(), 10u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].index, static_cast<std::int64_t>(i));
    EXPECT_EQ(frames[i].image.type(), CV_8UC1);
    EXPECT_EQ(frames[i].image.size(), cv::Size(64, 48));
    EXPECT_GT(frames[i].capture_ns, 0);
    EXPECT_EQ(frames[i].source, path);
    cv::Point peak;
    cv::minMaxLoc(frames[i].image, nullptr, nullptr, nullptr, &peak);
    EXPECT_NEAR(peak.x, 8 + 4 * static_cast<int>(i), 6);  // the spot moves as written
  }
}

// A video that ends early is an error after its good frames, not a quiet end of stream: a
// truncated file would give half its frames as if complete, and a skipped corrupt frame would
// shift every later frame's index.
TEST(VideoFileGrabber, AFileShorterThanItsHeaderSaysIsAnErrorAfterItsGoodFrames) {
  test::TempDir dir;
  const std::string path = dir.file("clip.avi");
  ASSERT_TRUE(write_clip(path, 40));
  std::ostringstream read;
  read << std::ifstream(path, std::ios::binary).rdbuf();
  const std::string bytes = read.str();
  ASSERT_GT(bytes.size(), 4000u);
  const std::string truncated = dir.file("truncated.avi");
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::string damaged_bytes = bytes;
  std::fill_n(damaged_bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2), 600, '\0');
  const std::string damaged = dir.file("damaged.avi");
  std::ofstream(damaged, std::ios::binary) << damaged_bytes;

  for (const std::string& file : {truncated, damaged}) {
    std::vector<Frame> frames;
    const auto r = drain(std::make_unique<VideoFileGrabber>(file), frames);
    EXPECT_EQ(r.outcome, GraphOutcome::Failed) << file;
    EXPECT_NE(r.message.find("video file '" + file + "': only " + std::to_string(frames.size()) +
                             " of the 40 frames its header announces could be decoded"),
              std::string::npos)
        << r.message;
    EXPECT_GT(frames.size(), 0u) << file;
    EXPECT_LT(frames.size(), 40u) << file;
  }
}

TEST(VideoFileGrabber, MissingFileIsAClearError) {
  const std::string e = error_of([] { VideoFileGrabber g("/nonexistent/dir/clip.avi"); });
  EXPECT_NE(e.find("video file not found"), std::string::npos) << e;
  EXPECT_NE(e.find("/nonexistent/dir/clip.avi"), std::string::npos) << e;
}

TEST(VideoFileGrabber, UnreadableFileIsAClearError) {
  test::TempDir dir;
  const std::string path = dir.file("garbage.avi");
  std::ofstream(path) << "this is not a video at all, just some text padding padding padding";
  const std::string e = error_of([&] { VideoFileGrabber g(path); });
  EXPECT_TRUE(e.find("cannot open video file") != std::string::npos ||
              e.find("no decodable frame") != std::string::npos)
      << e;
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(error_of([&] { VideoFileGrabber g(dir.path().string()); }).find("not a regular file"),
            std::string::npos);
}

class ImageSequence : public ::testing::Test {
 protected:
  void write_frames(int first, int count) {
    for (int i = 0; i < count; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%05d.png", first + i);
      ASSERT_TRUE(cv::imwrite(dir.file(name), colour_frame(i)));
    }
  }
  std::string pattern() const { return dir.file("%05d.png"); }
  test::TempDir dir;
};

TEST_F(ImageSequence, DeliversEveryFrameInOrderThenEnds) {
  write_frames(1, 6);  // starting at 1, as many tools number them
  auto g = std::make_unique<ImageSequenceGrabber>(pattern());
  EXPECT_EQ(g->first_number(), 1);
  EXPECT_EQ(g->length(), 6);
  std::vector<Frame> frames;
  EXPECT_EQ(drain(std::move(g), frames).outcome, GraphOutcome::Finished);
  ASSERT_EQ(frames.size(), 6u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].index, static_cast<std::int64_t>(i));
    EXPECT_EQ(frames[i].image.type(), CV_8UC1);
    EXPECT_EQ(frames[i].source, dir.file(cv::format("%05d.png", static_cast<int>(i) + 1)));
    cv::Point peak;
    cv::minMaxLoc(frames[i].image, nullptr, nullptr, nullptr, &peak);
    EXPECT_NEAR(peak.x, 8 + 4 * static_cast<int>(i), 3);
  }
}

TEST_F(ImageSequence, SixteenBitAndAlphaImagesBecomeEightBitGrey) {
  cv::Mat deep(10, 10, CV_16UC1, cv::Scalar(40000));
  ASSERT_TRUE(cv::imwrite(dir.file("00000.png"), deep));
  cv::Mat bgra(10, 10, CV_8UC4, cv::Scalar(100, 100, 100, 255));
  ASSERT_TRUE(cv::imwrite(dir.file("00001.png"), bgra));
  std::vector<Frame> frames;
  EXPECT_EQ(drain(std::make_unique<ImageSequenceGrabber>(pattern()), frames).outcome,
            GraphOutcome::Finished);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].image.type(), CV_8UC1);
  EXPECT_EQ(frames[0].image.at<std::uint8_t>(5, 5), 40000 / 256);
  EXPECT_EQ(frames[1].image.type(), CV_8UC1);
  EXPECT_EQ(frames[1].image.at<std::uint8_t>(5, 5), 100);
}

// The corrupt frame: a file with a PNG name and signature whose data is garbage.
void corrupt(const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  const char signature[] = "\x89PNG\r\n\x1a\n";
  f.write(signature, 8);
  f << "garbage instead of chunks";
}

TEST_F(ImageSequence, ACorruptFrameStopsTheGraphNamingTheFrame) {
  write_frames(0, 5);
  corrupt(dir.file("00002.png"));
  std::vector<Frame> frames;
  const auto r = drain(std::make_unique<ImageSequenceGrabber>(pattern()), frames);
  EXPECT_EQ(r.outcome, GraphOutcome::Failed);
  EXPECT_NE(r.message.find("frame 2"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("00002.png"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("cannot decode"), std::string::npos) << r.message;
  // The failure stops the graph at once: at most the frames before it reached the sink.
  ASSERT_LE(frames.size(), 2u);
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_EQ(frames[i].index, static_cast<std::int64_t>(i));
}

// A PNM header claiming more rows than OpenCV decodes makes cv::imread throw a cv::Exception
// rather than return an empty image: a corrupt frame like any other, named, and skippable.
TEST_F(ImageSequence, AnImageHeaderTooLargeForTheDecoderIsACorruptFrame) {
  for (const int i : {0, 1, 2}) {
    std::ofstream f(dir.file("0000" + std::to_string(i) + ".pbm"), std::ios::binary);
    f << (i == 1 ? std::string("P4\n8 21111111\n\x0e\x05\xd5")
                 : std::string("P5\n4 4\n255\n") + std::string(16, '\x40'));
  }
  std::vector<Frame> frames;
  const std::string pbm = dir.file("%05d.pbm");
  const auto stopped = drain(std::make_unique<ImageSequenceGrabber>(pbm), frames);
  EXPECT_EQ(stopped.outcome, GraphOutcome::Failed);
  EXPECT_NE(stopped.message.find("frame 1"), std::string::npos) << stopped.message;
  EXPECT_NE(stopped.message.find("00001.pbm"), std::string::npos) << stopped.message;
  EXPECT_NE(stopped.message.find("cannot decode"), std::string::npos) << stopped.message;
  frames.clear();
  const auto skipped =
      drain(std::make_unique<ImageSequenceGrabber>(pbm, CorruptFrame::Skip), frames);
  EXPECT_EQ(skipped.outcome, GraphOutcome::Finished) << skipped.message;
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].source, dir.file("00002.pbm"));
}

// A frame of another size mid-sequence kept "tracking" with poses 0.3 m off: it stops the
// sequence like a corrupt frame (or is skipped and counted with CorruptFrame::Skip).
TEST_F(ImageSequence, AFrameOfAnotherSizeIsABadFrame) {
  write_frames(0, 4);
  ASSERT_TRUE(cv::imwrite(dir.file("00002.png"), cv::Mat(40, 30, CV_8UC1, cv::Scalar(9))));
  std::vector<Frame> frames;
  const auto r = drain(std::make_unique<ImageSequenceGrabber>(pattern()), frames);
  EXPECT_EQ(r.outcome, GraphOutcome::Failed);
  EXPECT_NE(r.message.find("frame 2 ('" + dir.file("00002.png") +
                           "'): it is 30x40, the "
                           "sequence's first frame "),
            std::string::npos)
      << r.message;
  ASSERT_LE(frames.size(), 2u);

  frames.clear();
  std::uint64_t skipped = 0;
  EXPECT_EQ(drain(std::make_unique<ImageSequenceGrabber>(pattern(), CorruptFrame::Skip), frames,
                  [&](const FrameGrabber& g) {
                    skipped = dynamic_cast<const ImageSequenceGrabber&>(g).skipped_frames();
                  })
                .outcome,
            GraphOutcome::Finished);
  EXPECT_EQ(frames.size(), 3u);
  for (const Frame& f : frames) EXPECT_NE(f.image.cols, 30);
  EXPECT_EQ(skipped, 1u);
}

TEST_F(ImageSequence, ATruncatedFrameIsCorruptToo) {
  write_frames(0, 3);
  const std::string victim = dir.file("00001.png");
  std::filesystem::resize_file(victim, std::filesystem::file_size(victim) / 2);
  std::vector<Frame> frames;
  const auto r = drain(std::make_unique<ImageSequenceGrabber>(pattern()), frames);
  EXPECT_EQ(r.outcome, GraphOutcome::Failed);
  EXPECT_NE(r.message.find("frame 1"), std::string::npos) << r.message;
}

TEST_F(ImageSequence, SkipPolicyDropsTheCorruptFrameAndKeepsIndices) {
  write_frames(0, 5);
  corrupt(dir.file("00002.png"));
  auto g = std::make_unique<ImageSequenceGrabber>(pattern(), CorruptFrame::Skip);
  ImageSequenceGrabber& seq = *g;
  std::vector<Frame> frames;
  graph::NodeManager m;
  auto& node = m.adopt(std::move(g));
  auto& q = m.make<graph::QueueBuffer<Frame>>("frames");
  auto& w = m.make<FrameSink>("sink");
  graph::connect(node.output, q);
  graph::connect(q, w.input);
  EXPECT_EQ(m.run().outcome, GraphOutcome::Finished);
  ASSERT_EQ(w.frames.size(), 4u);
  EXPECT_EQ(w.frames[1].index, 1);
  EXPECT_EQ(w.frames[2].index, 3);  // index 2 is not reused
  EXPECT_EQ(seq.skipped_frames(), 1u);
  EXPECT_EQ(seq.stats().dropped, 1u);
}

TEST_F(ImageSequence, AGapInTheNumberingIsAnErrorNotAnEarlyEnd) {
  // 00000-00001, then 00003-00004: an error at open, not a quiet end after two frames.
  write_frames(0, 2);
  write_frames(3, 2);
  const std::string e = error_of([&] { ImageSequenceGrabber g(pattern()); });
  EXPECT_NE(e.find("'" + dir.file("00002.png") + "' is missing but '" + dir.file("00003.png") +
                   "' exists"),
            std::string::npos)
      << e;
}

TEST_F(ImageSequence, BadPatternsAndEmptySequencesAreClearErrors) {
  std::string e = error_of([&] { ImageSequenceGrabber g(dir.file("frame.png")); });
  EXPECT_NE(e.find("has no %d field"), std::string::npos) << e;
  e = error_of([&] { ImageSequenceGrabber g(dir.file("%s.png")); });
  EXPECT_NE(e.find("only %d"), std::string::npos) << e;
  e = error_of([&] { ImageSequenceGrabber g(dir.file("%d_%d.png")); });
  EXPECT_NE(e.find("more than one"), std::string::npos) << e;
  e = error_of([&] { ImageSequenceGrabber g(pattern()); });
  EXPECT_NE(e.find("no file found"), std::string::npos) << e;
}

TEST_F(ImageSequence, OpensThroughTheRegistry) {
  write_frames(0, 3);
  OpenedSource src = SourceRegistry::with_builtins().open(pattern());
  EXPECT_FALSE(src.live);
  EXPECT_NE(src.description.find("3 frames"), std::string::npos) << src.description;
}

// The stamps of a replay (frame_stamps.hpp): the read time never enters a frame's stamp, so
// the filter, dwell and blink see the same intervals however fast the files are read.
std::vector<Nanos> intervals(const std::vector<Frame>& frames) {
  std::vector<Nanos> out;
  for (std::size_t i = 1; i < frames.size(); ++i)
    out.push_back(frames[i].capture_ns - frames[i - 1].capture_ns);
  return out;
}

TEST(VideoFileGrabber, FramesAreStampedAtTheFilesRateOrTheOneGiven) {
  test::TempDir dir;
  const std::string path = dir.file("clip.avi");
  ASSERT_TRUE(write_clip(path, 4));  // 30 fps
  std::vector<Frame> frames;
  auto g = std::make_unique<VideoFileGrabber>(path);
  EXPECT_DOUBLE_EQ(g->fps(), 30.0);
  ASSERT_EQ(drain(std::move(g), frames).outcome, GraphOutcome::Finished);
  EXPECT_EQ(intervals(frames), (std::vector<Nanos>{33'333'333, 33'333'334, 33'333'333}));
  ASSERT_EQ(drain(std::make_unique<VideoFileGrabber>(path, "video", 25.0), frames).outcome,
            GraphOutcome::Finished);
  EXPECT_EQ(intervals(frames), (std::vector<Nanos>{40'000'000, 40'000'000, 40'000'000}));
  EXPECT_NE(error_of([&] { VideoFileGrabber v(path, "video", -3.0); }).find("frame rate"),
            std::string::npos);
}

TEST_F(ImageSequence, APlainSequenceIsStampedAtThirtyFramesASecondOrTheRateGiven) {
  write_frames(0, 4);
  std::vector<Frame> frames;
  ASSERT_EQ(drain(std::make_unique<ImageSequenceGrabber>(pattern()), frames).outcome,
            GraphOutcome::Finished);
  EXPECT_EQ(intervals(frames), (std::vector<Nanos>{33'333'333, 33'333'334, 33'333'333}));
  EXPECT_GT(frames[0].capture_ns, 0);
  ASSERT_EQ(
      drain(std::make_unique<ImageSequenceGrabber>(pattern(), CorruptFrame::Stop, "seq", 60.0),
            frames)
          .outcome,
      GraphOutcome::Finished);
  EXPECT_EQ(intervals(frames), (std::vector<Nanos>{16'666'667, 16'666'666, 16'666'667}));
}

TEST_F(ImageSequence, ARecordingReplaysWithItsRecordedStamps) {
  write_frames(0, 3);
  std::ofstream(dir.file(kFrameStampsFile)) << "index,capture_ns\n0,5000\n1,21000007\n2,90000000\n";
  auto g = std::make_unique<ImageSequenceGrabber>(pattern());
  EXPECT_TRUE(g->recorded());
  std::vector<Frame> frames;
  ASSERT_EQ(drain(std::move(g), frames).outcome, GraphOutcome::Finished);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].capture_ns, 5000);
  EXPECT_EQ(frames[1].capture_ns, 21000007);
  EXPECT_EQ(frames[2].capture_ns, 90000000);
  OpenedSource src = SourceRegistry::with_builtins().open(pattern());
  EXPECT_FALSE(src.stamps_are_now);
  EXPECT_NE(src.description.find("a recording: its recorded stamps"), std::string::npos)
      << src.description;
  // A rate would replace the recorded times: refused.
  EXPECT_NE(error_of([&] {
              ImageSequenceGrabber s(pattern(), CorruptFrame::Stop, "seq", 60.0);
            }).find("is a recording: its frames carry their capture stamps"),
            std::string::npos);
}

TEST_F(ImageSequence, ARecordingWhoseStampsDoNotMatchItsFilesIsRefused) {
  write_frames(0, 3);
  const std::string csv = dir.file(kFrameStampsFile);
  const auto refusal = [&](const std::string& text) {
    std::ofstream(csv) << text;
    return error_of([&] { ImageSequenceGrabber g(pattern()); });
  };
  std::string e = refusal("index,capture_ns\n0,1\n2,3\n");
  EXPECT_NE(e.find("has no stamp for frame 1"), std::string::npos) << e;
  EXPECT_NE(e.find("00001.png"), std::string::npos) << e;
  e = refusal("index,capture_ns\n0,1\n1,x2\n2,3\n");
  EXPECT_NE(e.find(csv + "' line 3: '1,x2' is not 'index,capture_ns'"), std::string::npos) << e;
  e = refusal("frame,stamp\n0,1\n");
  EXPECT_NE(e.find("line 1: expected the header 'index,capture_ns'"), std::string::npos) << e;
  e = refusal("index,capture_ns\n0,1\n0,2\n1,3\n2,4\n");
  EXPECT_NE(e.find("line 3: frame 0 is given twice"), std::string::npos) << e;
}

TEST(Grey, ConvertsOrRefuses) {
  EXPECT_EQ(to_grey8(cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 0, 255))).at<std::uint8_t>(0, 0), 76);
  EXPECT_THROW(to_grey8(cv::Mat()), SourceError);
  EXPECT_THROW(to_grey8(cv::Mat(4, 4, CV_32FC1)), SourceError);
  EXPECT_THROW(to_grey8(cv::Mat(4, 4, CV_8UC2)), SourceError);
}

// read_grey8 decodes the formats a camera or an image tool writes, and refuses OpenCV's other
// decoders before they see the file: GDCM aborts the process on a truncated DICOM file (found
// by vg_image_fuzz; the file below is that input).
TEST(Grey, ReadsTheCameraFormatsAndRefusesTheOthersBeforeDecoding) {
  test::TempDir dir;
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(120));
  for (const char* ext : {"png", "jpg", "bmp", "pgm", "ppm", "pbm", "tif", "webp", "jp2"}) {
    const std::string path = dir.file(std::string("grey.") + ext);
    cv::Mat written = image;
    if (std::string(ext) == "ppm") cv::cvtColor(image, written, cv::COLOR_GRAY2BGR);
    ASSERT_TRUE(cv::imwrite(path, written)) << ext;
    const cv::Mat back = read_grey8(path);
    EXPECT_EQ(back.size(), image.size()) << ext;
  }
  int refused = 0;
  for (const char* ext : {"hdr", "exr", "ras"}) {
    const std::string path = dir.file(std::string("other.") + ext);
    cv::Mat written = image;
    if (std::string(ext) != "ras") image.convertTo(written, CV_32FC1);
    if (!cv::imwrite(path, written)) continue;  // an OpenCV built without that encoder
    try {
      read_grey8(path);
      ADD_FAILURE() << ext << " was decoded";
    } catch (const SourceError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("not a PNG, JPEG, JPEG 2000, BMP, PNM, TIFF or WebP"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_GE(refused, 2);  // Radiance and Sun raster: OpenCV always has their encoders
  // vg_image_fuzz's input (tracker/io/fuzz/seeds/gdcm-truncated.dcm): 'DICM' at byte 128.
  const std::string dicom(
      "\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x01\x01\x00\x00\x00\x00\x00"
      "\x00\x15\x00\x00\x00\x04\x08\x06\x00\x00\x00\xad\x04\x4e\x43\x00"
      "\x50\x34\x0a\x38\x20\x32\x31\x31\x31\x31\x31\x31\x00\x00\x22\x49"
      "\x44\x41\x54\x08\x1d\x6d\xc1\x41\x01\x00\x00\x00\x06\x00\x00\x00"
      "\x04\x08\x06\x00\x00\x00\xad\x04\x4e\x43\x00\x00\x00\x22\x49\x44"
      "\x41\x54\x08\x1d\x6d\xc1\x41\x01\x00\x00\x00\x01\x31\xbe\x97\x5a"
      "\x3c\xb1\x14\xb0\x19\x1a\x1d\x86\x46\x87\xa1\xd1\x61\x68\x0a\x74"
      "\x0c\x43\x6d\x05\x75\x50\xdd\xcd\x0a\x00\x00\x00\x00\x01\x71\xbe"
      "\x44\x49\x43\x4d\x14\x87\x4d",
      135);
  {
    std::ofstream f(dir.file("truncated.dcm"), std::ios::binary);
    f << dicom;
  }
  EXPECT_THROW(read_grey8(dir.file("truncated.dcm")), SourceError);
  EXPECT_THROW(read_grey8(dir.file("missing.png")), SourceError);
}

}  // namespace
}  // namespace vg::io
