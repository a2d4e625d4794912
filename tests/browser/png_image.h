#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavsim::testing {

// An 8-bit RGB image decoded from a PNG file (what Chromium's --screenshot writes):
// colour types 2 (RGB) and 6 (RGBA, alpha dropped), bit depth 8, no interlace.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
};

inline std::uint32_t readBigEndian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

inline RgbImage decodePng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (data.size() < 8 || !std::equal(signature, signature + 8, data.begin())) {
    throw std::runtime_error(path + ": not a PNG file");
  }
  RgbImage image;
  int colour_type = -1, channels = 0;
  std::vector<unsigned char> compressed;
  for (std::size_t at = 8; at + 12 <= data.size();) {
    const std::uint32_t length = readBigEndian32(&data[at]);
    const std::string type(reinterpret_cast<const char*>(&data[at + 4]), 4);
    const unsigned char* body = &data[at + 8];
    if (at + 12 + length > data.size()) throw std::runtime_error(path + ": truncated chunk");
    if (type == "IHDR") {
      image.width = static_cast<int>(readBigEndian32(body));
      image.height = static_cast<int>(readBigEndian32(body + 4));
      colour_type = body[9];
      if (body[8] != 8 || (colour_type != 2 && colour_type != 6) || body[12] != 0) {
        throw std::runtime_error(path + ": only 8-bit RGB or RGBA, non-interlaced PNG is decoded");
      }
      channels = colour_type == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      compressed.insert(compressed.end(), body, body + length);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (channels == 0) throw std::runtime_error(path + ": no IHDR chunk");
  const std::size_t stride = static_cast<std::size_t>(image.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * image.height);
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, compressed.data(), compressed.size()) != Z_OK ||
      raw_size != raw.size()) {
    throw std::runtime_error(path + ": the image data does not inflate to its size");
  }
  // Undo the per-row filters (PNG specification, section 9).
  std::vector<unsigned char> previous(stride, 0), row(stride);
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* line = &raw[y * (stride + 1) + 1];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(channels) ? row[x - channels] : 0;
      const int b = previous[x];
      const int c = x >= static_cast<std::size_t>(channels) ? previous[x - channels] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default:
          throw std::runtime_error(path + ": unknown PNG row filter");
      }
      row[x] = static_cast<unsigned char>(line[x] + predictor);
    }
    for (int x = 0; x < image.width; ++x) {
      for (int k = 0; k < 3; ++k) {
        image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3 + k] = row[x * channels + k];
      }
    }
    previous.swap(row);
  }
  return image;
}

}  // namespace uavsim::testing
