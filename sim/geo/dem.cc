#include "sim/geo/dem.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <vector>

#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim::geo {

struct Dem::Impl {
  int width = 0, height = 0;
  double gt[6] = {0, 1, 0, 0, 0, 1};  // pixel -> raster CRS
  double inv[6] = {0, 1, 0, 0, 0, 1};
  std::vector<float> values;
  std::optional<double> nodata;
  std::unique_ptr<OGRCoordinateTransformation> to_raster;  // lon/lat WGS 84 -> raster CRS

  bool valid(int i, int j) const {
    const float v = values[static_cast<std::size_t>(j) * width + i];
    return std::isfinite(v) && !(nodata && v == static_cast<float>(*nodata));
  }
  double at(int i, int j) const { return values[static_cast<std::size_t>(j) * width + i]; }
};

namespace {

std::string gdalError() {
  const char* m = CPLGetLastErrorMsg();
  return m != nullptr && *m != '\0' ? std::string(m) : std::string("no reason given");
}

}  // namespace

Dem::Dem(const std::string& path, const LoadOptions& options)
    : impl_(std::make_unique<Impl>()), path_(path) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  CPLPushErrorHandler(CPLQuietErrorHandler);
  struct Pop {
    ~Pop() { CPLPopErrorHandler(); }
  } pop;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw LoadError(path, 0, 0, "cannot read the DEM: not a regular file");
  }
  CPLErrorReset();
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly)));
  if (!ds) throw LoadError(path, 0, 0, "GDAL cannot read it as a raster: " + gdalError());
  if (ds->GetRasterCount() < 1) throw LoadError(path, 0, 0, "the DEM has no raster band");
  Impl& d = *impl_;
  d.width = ds->GetRasterXSize();
  d.height = ds->GetRasterYSize();
  const double pixels = static_cast<double>(d.width) * d.height;
  if (pixels > kMaxPixels && !options.allow_large) {
    throw LoadError(path, 0, 0,
                    "the DEM has " + formatCount(pixels) + " pixels (" + formatBytes(pixels * 4.0) +
                        " as floats); at most " + formatCount(kMaxPixels) +
                        " (--allow-large lifts this)");
  }
  if (ds->GetGeoTransform(d.gt) != CE_None) {
    throw LoadError(path, 0, 0, "the DEM has no geotransform: its pixels are not placed on Earth");
  }
  if (!GDALInvGeoTransform(d.gt, d.inv)) {
    throw LoadError(path, 0, 0, "the DEM's geotransform cannot be inverted");
  }
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  if (srs == nullptr || srs->IsEmpty()) {
    throw LoadError(path, 0, 0, "the DEM declares no coordinate reference system");
  }
  OGRSpatialReference raster_srs(*srs);
  raster_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  d.to_raster.reset(OGRCreateCoordinateTransformation(&wgs84, &raster_srs));
  if (!d.to_raster) {
    throw LoadError(path, 0, 0, "no transformation from WGS 84 to the DEM's CRS: " + gdalError());
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  if (has_nodata) d.nodata = nodata;
  d.values.resize(static_cast<std::size_t>(pixels));
  if (band->RasterIO(GF_Read, 0, 0, d.width, d.height, d.values.data(), d.width, d.height,
                     GDT_Float32, 0, 0) != CE_None) {
    throw LoadError(path, 0, 0, "cannot read the DEM's heights: " + gdalError());
  }
  // The ground size of a pixel at the raster's centre: its neighbours' distance on the ellipsoid.
  std::unique_ptr<OGRCoordinateTransformation> to_wgs(
      OGRCreateCoordinateTransformation(&raster_srs, &wgs84));
  const auto geodetic = [&](double i, double j) {
    double x = d.gt[0] + i * d.gt[1] + j * d.gt[2];
    double y = d.gt[3] + i * d.gt[4] + j * d.gt[5];
    if (to_wgs) to_wgs->Transform(1, &x, &y);
    return LatLon{y, x};
  };
  const double ci = 0.5 * d.width, cj = 0.5 * d.height;
  pixel_m_ = std::min(geodesicDistance_m(geodetic(ci, cj), geodetic(ci + 1, cj)),
                      geodesicDistance_m(geodetic(ci, cj), geodetic(ci, cj + 1)));
}

Dem::~Dem() = default;

std::optional<double> Dem::height_m(LatLon p) const {
  const Impl& d = *impl_;
  double x = p.lon_deg, y = p.lat_deg;
  if (!d.to_raster->Transform(1, &x, &y)) return std::nullopt;
  // Pixel coordinates with pixel centres at integers.
  const double u = d.inv[0] + x * d.inv[1] + y * d.inv[2] - 0.5;
  const double v = d.inv[3] + x * d.inv[4] + y * d.inv[5] - 0.5;
  if (!(u >= -0.5 && v >= -0.5 && u <= d.width - 0.5 && v <= d.height - 0.5)) return std::nullopt;
  const double uc = std::clamp(u, 0.0, d.width - 1.0), vc = std::clamp(v, 0.0, d.height - 1.0);
  const int i0 = std::min(static_cast<int>(uc), std::max(d.width - 2, 0));
  const int j0 = std::min(static_cast<int>(vc), std::max(d.height - 2, 0));
  const int i1 = std::min(i0 + 1, d.width - 1), j1 = std::min(j0 + 1, d.height - 1);
  for (int j : {j0, j1}) {
    for (int i : {i0, i1}) {
      if (!d.valid(i, j)) return std::nullopt;
    }
  }
  const double fu = std::clamp(uc - i0, 0.0, 1.0), fv = std::clamp(vc - j0, 0.0, 1.0);
  return (1 - fv) * ((1 - fu) * d.at(i0, j0) + fu * d.at(i1, j0)) +
         fv * ((1 - fu) * d.at(i0, j1) + fu * d.at(i1, j1));
}

}  // namespace uavsim::sim::geo
