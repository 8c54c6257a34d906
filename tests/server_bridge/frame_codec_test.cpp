#include "server_bridge/codec/frame_codec.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ssl::server_bridge {
namespace {

std::vector<std::string> drain(FrameDecoder& d) {
  std::vector<std::string> out;
  while (auto f = d.next()) out.emplace_back(*f);
  return out;
}

TEST(FrameCodec, PrefixIsBigEndianLength) {
  const std::string frame = encode_frame("(syn)");
  ASSERT_EQ(frame.size(), 9u);
  EXPECT_EQ(frame.substr(0, 4), std::string("\0\0\0\x05", 4));
  EXPECT_EQ(frame.substr(4), "(syn)");
  const std::string big = encode_frame(std::string(0x01020304 & 0xffff, 'x'));
  EXPECT_EQ(static_cast<unsigned char>(big[2]), 0x03);
  EXPECT_EQ(static_cast<unsigned char>(big[3]), 0x04);
}

TEST(FrameCodec, SplitReadsAreReassembled) {
  const std::string stream = encode_frame("(time (now 1.00))") + encode_frame("(GS (t 0.00) (pm PlayOn))");
  for (std::size_t piece = 1; piece <= stream.size(); ++piece) {
    FrameDecoder d;
    std::vector<std::string> frames;
    for (std::size_t i = 0; i < stream.size(); i += piece) {
      d.feed(std::string_view(stream).substr(i, piece));
      for (auto& f : drain(d)) frames.push_back(f);
    }
    ASSERT_EQ(frames.size(), 2u) << "piece " << piece;
    EXPECT_EQ(frames[0], "(time (now 1.00))");
    EXPECT_EQ(frames[1], "(GS (t 0.00) (pm PlayOn))");
    EXPECT_EQ(d.buffered_bytes(), 0u);
  }
}

TEST(FrameCodec, SeveralFramesInOneRead) {
  FrameDecoder d;
  d.feed(encode_frame("a") + encode_frame("bb") + encode_frame("ccc") + std::string("\0\0", 2));
  EXPECT_EQ(drain(d), (std::vector<std::string>{"a", "bb", "ccc"}));
  EXPECT_EQ(d.buffered_bytes(), 2u);  // half a prefix waits for the rest
}

TEST(FrameCodec, LengthOverLimitIsAStickyError) {
  FrameDecoder d(1024);
  d.feed(std::string("\x00\x10\x00\x00", 4) + "abc");
  EXPECT_FALSE(d.next());
  ASSERT_TRUE(d.error());
  EXPECT_NE(d.error()->find("1048576 bytes exceeds the limit of 1024"), std::string::npos);
  d.feed(encode_frame("ok"));
  EXPECT_FALSE(d.next());  // a broken stream cannot be resynchronised
}

TEST(FrameCodec, ZeroLengthFramesAreSkipped) {
  FrameDecoder d;
  d.feed(std::string(4, '\0') + encode_frame("x") + std::string(4, '\0'));
  EXPECT_EQ(drain(d), std::vector<std::string>{"x"});
  EXPECT_EQ(d.empty_frames(), 2u);
  EXPECT_FALSE(d.error());
}

TEST(FrameCodec, TruncatedFrameWaits) {
  FrameDecoder d;
  const std::string f = encode_frame("(time (now 1.00))");
  d.feed(f.substr(0, f.size() - 1));
  EXPECT_FALSE(d.next());
  EXPECT_FALSE(d.error());
  d.feed(f.substr(f.size() - 1));
  EXPECT_EQ(drain(d), std::vector<std::string>{"(time (now 1.00))"});
}

}  // namespace
}  // namespace ssl::server_bridge
