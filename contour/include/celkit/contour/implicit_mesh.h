#pragma once
// Marching cubes over the slab between two keys (de Juan & Bodenheimer Sec. 4.2: "a marching
// cubes algorithm then creates a mesh describing the implicit surface"), with OpenVDB's
// tools::volumeToMesh. The implicit function is sampled only where its zero set can be: a band
// around both keys' contours plus the pixels where the keys disagree. Everywhere else the sign
// is known from the keys (inside both, or outside both) and is stored as +-background tiles, as
// in any narrow-band level set. Between two keys the zero set lies where they disagree, or near
// their edges; further out a local fit only extrapolates, so the band's rim takes the keys' sign.
#include <cstddef>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/contour/rbf_interpolant.h>
#include <celkit/contour/triangle_mesh.h>

namespace celkit::contour {

struct SlabSampling {
  int z_levels = 2;          // voxel layers between the keys (1 to 6)
  int band_radius = 2;       // pixels sampled on each side of a contour
};

struct SlabMesh {
  TriangleMesh mesh;  // pixel coordinates of the masks' frame; the part a slice at z in [0, D] meets
  std::size_t sampled_voxels = 0;   // implicit-function evaluations made
  std::size_t clamped_rim_pixels = 0;  // band-edge pixels whose fitted sign was overruled
};

// inside_a and inside_b: CV_8U masks of the same size (nonzero = inside) of the aligned keys, key
// A at z = 0 and key B at z = key_spacing (pixels); the voxel (i, j) sits at pixel (i, j). `also_sample` (optional, the same size) adds pixels to the
// band, e.g. where user constraint points pull the surface away from both keys. Throws
// InputError if the sizes differ or the spacing is not positive.
SlabMesh mesh_implicit_slab(const RbfInterpolant& surface, const cv::Mat& inside_a, const cv::Mat& inside_b,
                            double key_spacing, const SlabSampling& sampling, const cv::Mat& also_sample = {});

}  // namespace celkit::contour
