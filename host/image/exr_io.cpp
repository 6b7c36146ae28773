#include "image/exr_io.h"

#include <Imath/half.h>
#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <cstring>
#include <exception>

#include "util/errors.h"

namespace smoothrt {
namespace {

// OpenEXR writes through a seekable stream: this one is a string.
class StringOStream : public Imf::OStream {
 public:
  StringOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (pos_ + std::size_t(n) > bytes_.size()) bytes_.resize(pos_ + std::size_t(n));
    std::memcpy(bytes_.data() + pos_, c, std::size_t(n));
    pos_ += std::size_t(n);
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = pos; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
  std::size_t pos_ = 0;
};

class StringIStream : public Imf::IStream {
 public:
  explicit StringIStream(const std::string& bytes) : Imf::IStream("memory"), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (pos_ + std::size_t(n) > bytes_.size()) throw Iex::InputExc("unexpected end of file");
    std::memcpy(c, bytes_.data() + pos_, std::size_t(n));
    pos_ += std::size_t(n);
    return pos_ < bytes_.size();
  }
  uint64_t tellg() override { return pos_; }
  void seekg(uint64_t pos) override { pos_ = pos; }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string encode_exr(std::uint32_t width, std::uint32_t height,
                       const std::vector<ExrChannel>& channels) {
  const std::size_t n = std::size_t(width) * height;
  Imf::Header header{int(width), int(height)};
  header.lineOrder() = Imf::INCREASING_Y;
  header.compression() = Imf::ZIP_COMPRESSION;
  // Half channels need their own buffers; float ones are read in place.
  std::vector<std::vector<Imath::half>> halves;
  halves.reserve(channels.size());
  Imf::FrameBuffer frame;
  for (const ExrChannel& c : channels) {
    const Imf::PixelType type = c.half ? Imf::HALF : Imf::FLOAT;
    header.channels().insert(c.name, Imf::Channel(type));
    if (c.half) {
      halves.emplace_back(c.values.begin(), c.values.begin() + std::ptrdiff_t(n));
      frame.insert(c.name, Imf::Slice(type, reinterpret_cast<char*>(halves.back().data()),
                                      sizeof(Imath::half), sizeof(Imath::half) * width));
    } else {
      frame.insert(
          c.name,
          Imf::Slice(type, const_cast<char*>(reinterpret_cast<const char*>(c.values.data())),
                     sizeof(float), sizeof(float) * width));
    }
  }
  StringOStream stream;
  {
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frame);
    file.writePixels(int(height));
  }  // the destructor finishes the file (the line offset table)
  return stream.take();
}

ExrImage decode_exr(const std::string& bytes, const std::string& name) {
  try {
    StringIStream stream(bytes);
    Imf::InputFile file(stream);
    const Imath::Box2i window = file.header().dataWindow();
    ExrImage image;
    image.width = std::uint32_t(window.max.x - window.min.x + 1);
    image.height = std::uint32_t(window.max.y - window.min.y + 1);
    const std::size_t n = std::size_t(image.width) * image.height;
    Imf::FrameBuffer frame;
    const Imf::ChannelList& list = file.header().channels();
    for (auto it = list.begin(); it != list.end(); ++it)
      image.channels.push_back({it.name(), it.channel().type == Imf::HALF, std::vector<float>(n)});
    // Every channel read as float; the slice's base is shifted so that the
    // data window's corner lands on element 0.
    for (ExrChannel& c : image.channels) {
      char* base = reinterpret_cast<char*>(c.values.data()) -
                   (std::ptrdiff_t(window.min.x) + std::ptrdiff_t(window.min.y) * image.width) *
                       std::ptrdiff_t(sizeof(float));
      frame.insert(c.name,
                   Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * image.width));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& e) {
    throw InputError(name, 0, std::string("not a readable OpenEXR file: ") + e.what());
  }
}

}  // namespace smoothrt
