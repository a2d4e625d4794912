#pragma once

#include <memory>
#include <optional>
#include <string>

#include "sim/geo/local_frame.h"
#include "sim/scenario/input_limits.h"

namespace uavsim::sim::geo {

// A digital elevation model: the first band of any raster GDAL reads (GeoTIFF, SRTM .hgt, ESRI
// ASCII grids, ...), in whatever coordinate reference system it declares. Heights are the
// raster's values in metres (its vertical datum: orthometric for SRTM).
class Dem {
 public:
  // Reads the whole band. Throws LoadError for a file GDAL cannot open, a raster without a
  // coordinate reference system or geotransform, or one of more than kMaxPixels pixels (unless
  // --allow-large).
  explicit Dem(const std::string& path, const LoadOptions& options = {});
  ~Dem();
  Dem(const Dem&) = delete;
  Dem& operator=(const Dem&) = delete;

  // The height at p, bilinear between the four nearest pixel centres (nearest at the raster's
  // edge); none outside the raster or where a pixel in reach is nodata.
  std::optional<double> height_m(LatLon p) const;
  // The ground size of one pixel, metres (the smaller of its sides, at the raster's centre).
  double pixelSize_m() const { return pixel_m_; }
  const std::string& path() const { return path_; }

  static constexpr double kMaxPixels = 1 << 28;  // 1 GB of heights as floats

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  double pixel_m_ = 0.0;
};

}  // namespace uavsim::sim::geo
