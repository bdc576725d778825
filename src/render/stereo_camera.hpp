// Stereo camera pairs (thesis section 3.3.3). Off-axis: two parallel cameras, eyes D_eye apart along
// the camera's right axis, each with an asymmetric frustum so both share one projection plane at the
// convergence distance (equations 3.1-3.9): no vertical parallax. Toe-in: symmetric frusta turned to
// the convergence point, kept only for comparison (it has vertical parallax).
//
// Units: scene millimetres; angles in degrees. Parallax on the projection plane is
//   p(z) = D_eye * (z - D_conv) / z     (z: distance from the eyes' plane along the view direction)
// negative (crossed, in front of the screen) for z < D_conv, positive (uncrossed) beyond.
#pragma once

#include "core/math.hpp"
#include "render/camera.hpp"

namespace airclay {

struct StereoParams {
  double fov_deg = 50;       // vertical field of view
  double aspect = 16.0 / 9;  // rho: width / height of each eye's image
  double near_plane = 1;     // D_near
  double far_plane = 10000;
  double convergence = 600;  // D_conv: distance of the projection (zero-parallax) plane
  double eye_separation = 20;  // D_eye, scene mm
};

// The clipping planes of one frustum at the near plane, as glFrustum takes them.
struct Frustum {
  double left = 0, right = 0, bottom = 0, top = 0;
};

struct OffAxisFrusta {
  Frustum left_eye, right_eye;
  double w_half = 0;   // (3.3) half width of the projection plane
  double d_small = 0;  // (3.4)
  double d_large = 0;  // (3.5)
};

// Equations 3.1-3.9.
OffAxisFrusta off_axis_frusta(const StereoParams& p);

enum class StereoMethod { OffAxis, ToeIn };

// Both eyes' views of a camera: index 0 is the left eye, 1 the right.
struct StereoViews {
  CameraView eye[2];
};

StereoViews stereo_views(const CameraState& camera, const StereoParams& p, StereoMethod method = StereoMethod::OffAxis);

// Parallax on the projection plane (scene mm) of a point at distance z in front of the eyes.
double plane_parallax(const StereoParams& p, double z);
// The same in pixels of an eye image of the given width.
double parallax_pixels(const StereoParams& p, double z, double image_width_px);

// The physical viewing set-up: what a parallax on the projection plane becomes on the real screen.
struct ViewingSetup {
  double screen_width_mm = 520;     // a 24" 16:9 monitor
  double viewer_distance_mm = 600;
  double interocular_mm = 63.5;
  // Largest crossed (in front of the screen) parallax allowed, in screen mm; default 1/30 of the
  // viewing distance, the thesis's rule of thumb.
  double max_crossed_mm() const { return viewer_distance_mm / 30.0; }
};

double parallax_on_screen_mm(const StereoParams& p, double z, const ViewingSetup& setup);

struct ParallaxRange {
  double nearest = 0, farthest = 0;        // z of the visible scene, mm from the eyes
  double crossed_mm = 0, uncrossed_mm = 0;  // on the physical screen: most negative, most positive
};
ParallaxRange parallax_range(const StereoParams& p, const ViewingSetup& setup, double nearest, double farthest);

// The eye separation that keeps the visible depth range [nearest, farthest] inside the budget: the
// crossed parallax of the nearest point within max_crossed_mm and the uncrossed parallax of the
// farthest within the interocular distance (beyond it the eyes would diverge). Never above `wanted`.
double budgeted_eye_separation(const StereoParams& p, const ViewingSetup& setup, double nearest, double farthest,
                               double wanted, double max_crossed_mm);

}  // namespace airclay
