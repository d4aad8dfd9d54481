#pragma once
// One character layer between two keys (de Juan & Bodenheimer Sec. 4.1-4.2), in three stages
// that can be timed apart:
//   fit_layer_surface  silhouettes -> clockwise contours with normals -> the keys aligned (by
//                      centroids, or ICP) -> an implicit surface in (x, y, z) through key A's
//                      contour at z = 0 and key B's at z = D, with Carr et al.'s off-surface
//                      points at +-epsilon along the normals (value +-epsilon);
//   mesh_layer_surface marching cubes over the slab (OpenVDB), then the CGAL slicer;
//   place_slice        the slice at z = t D, the alignment undone, and the Sec. 4.1 reassembly:
//                      centroid interpolated at t, and the scale s = sqrt(A(t) / A_tween) with
//                      the area A(t) interpolated between the keys' areas.
#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/contour/implicit_mesh.h>
#include <celkit/contour/layer_alignment.h>
#include <celkit/contour/layer_edits.h>
#include <celkit/contour/mesh_slicer.h>
#include <celkit/contour/rbf_interpolant.h>

namespace celkit::contour {

// How a layer's keys are aligned before the fit (Sec. 4.2). None: as they are. Centroid: the
// paper's default. Icp: a rigid motion by iterative closest points. BestOverlap: whichever of
// the three makes the keys overlap most (IoU) - a layer that is partly still (feet planted
// while the torso sways) is better left unaligned, a head that moves as a whole is better
// centred; measured on the kid keys in the closing note of issue 3.
enum class Alignment { None, Centroid, Icp, BestOverlap };

// Sec. 4.2 keeps the key planes "close enough not to cause any inward bowing", relative to the
// scale of the contour points. Between the planes the r^3 surface bows by about curvature x D^2,
// and curvature lives on the contours' pixel grid, so D is set in pixels. Measured on the kid
// keys (identical keys back, IoU of the layers): D = 1, 2 give 1.0000; D = 4 gives 0.9993-1.0;
// D = 8 gives 0.996; the paper-like 5 % of the layer's size (10-15 px) gives 0.988-0.998.
inline constexpr double kDefaultKeySpacing = 2.0;

struct ContourOptions {
  Alignment alignment = Alignment::BestOverlap;
  double key_spacing = kDefaultKeySpacing;  // z distance between the key planes, pixels
  double normal_offset = 1.0;  // Carr's epsilon, pixels
  int normal_stride = 4;       // an off-surface pair at every n-th contour point
  RbfOptions rbf;
  SlabSampling sampling;       // the marching-cubes band and z levels
};

// The fitted surface and everything needed to read it back, in the layer's working frame: key A's
// image coordinates shifted by `origin` (a crop around both aligned keys).
struct LayerSurface {
  RigidMotion motion;         // key A -> key B (image coordinates)
  cv::Point origin;           // image position of the working frame's (0, 0)
  cv::Mat inside_a, inside_b;  // the aligned keys in the working frame
  cv::Mat guided;              // where constraint points pull the surface (CV_8U), or empty
  double key_spacing = 0;
  double area_a = 0, area_b = 0;
  cv::Point2d centroid_a, centroid_b;
  std::vector<RbfSample> samples;
  std::unique_ptr<RbfInterpolant> surface;
};

// Throws InputError if a mask is empty or the sizes differ, NumericError if the fit fails.
LayerSurface fit_layer_surface(const cv::Mat& mask_a, const cv::Mat& mask_b, const ContourOptions& options = {},
                               const LayerEdits& edits = {});

struct LayerMesh {
  SlabMesh slab;
  MeshSlicer slicer;
};

LayerMesh mesh_layer_surface(const LayerSurface& layer, const SlabSampling& sampling);

struct LayerSlice {
  std::vector<Polygon> polygons;  // image coordinates, closed
  cv::Mat mask;                   // CV_8U 0/255, the image's size
  double area_before_scaling = 0;  // A_tween, pixels
  double scale = 1;               // s of Sec. 4.1
};

// The inbetween at t in [0, 1] on an image of `size`. t = 0 and t = 1 give the keys' own contours.
LayerSlice place_slice(const LayerSurface& layer, const LayerMesh& mesh, double t, cv::Size size);

// The three stages together: fit and mesh once, then any number of slices.
class LayerInbetween {
 public:
  LayerInbetween(const cv::Mat& mask_a, const cv::Mat& mask_b, const ContourOptions& options = {},
                 const LayerEdits& edits = {});
  LayerSlice at(double t) const { return place_slice(surface_, mesh_, t, size_); }
  const LayerSurface& surface() const { return surface_; }
  const LayerMesh& mesh() const { return mesh_; }

 private:
  cv::Size size_;
  LayerSurface surface_;
  LayerMesh mesh_;
};

}  // namespace celkit::contour
