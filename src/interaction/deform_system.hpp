// The elastic deformation as a hand tool (F10, thesis section 4.3): R makes an object's vertex
// selection its fixed region F (red), Enter its handle H (blue); a fist then drags H — the palm's
// motion and turn applied to H about its barycentre — and the mesh follows live, elastic, with the
// energy and constraint type the panel shows (N: next energy, E: detail-preserving or linear).
//
// The system is factorised on a background thread as soon as both regions are set, so the window
// never waits for it; a fist made before it is ready starts the drag when it is, H catching up with the
// hand's motion since the fist. Drags accumulate on
// one rest shape (the mesh the regions were set on): the second drag goes on from where the first left
// H, so repeated small drags give the same shape as one long one, not a pile-up of distortions. Each
// frame of a drag runs a few warm-started detail alternations (modelling/live_drag.hpp); on a mesh of
// more than kProxyAbove vertices they run on a coarse proxy, also prepared on a thread, and the full
// mesh converges in the background whenever the hand holds still. When the fist opens the shape is
// converged and committed as one undoable step.
#pragma once

#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "input/gestures.hpp"
#include "input/hand_pose.hpp"
#include "modelling/deformation.hpp"
#include "modelling/deformation_proxy.hpp"
#include "modelling/live_drag.hpp"
#include "scene/edit_commands.hpp"

namespace airclay {

// At most this many detail alternations more when the fist opens (kLiveAlternations each frame before).
inline constexpr int kReleaseAlternations = 30;

class DeformSystem {
 public:
  DeformSystem();
  ~DeformSystem();

  void update(const HandFrame& frame, const PoseTracker& poses, Scene& scene, CommandStack& commands);
  // Commits a drag in progress (tool change, the hand leaving).
  void finish(Scene& scene, CommandStack& commands);

  const DeformationOptions& options() const { return options_; }
  // A one-line state for the panel: energy, constraints, and what the tool waits for or did last.
  std::string status() const;
  std::vector<std::string> take_notices() { return std::exchange(notices_, {}); }

 private:
  // A deformation set up for one object: the rest mesh, the factorised system (or its job), its proxy
  // (or its job) on a large mesh, the drag, where H is.
  struct Session {
    Entity entity = kNoEntity;
    MeshAssetPtr rest;       // the asset the regions were set on
    MeshAssetPtr shown;      // the asset the object shows from this session (rest, then each commit)
    DeformationRegions regions;
    DeformationOptions options;
    std::shared_future<std::shared_ptr<const Deformer>> job;
    std::shared_ptr<const Deformer> deformer;  // once the job is done
    std::shared_future<std::shared_ptr<const ProxyDeformer>> proxy_job;  // meshes above kProxyAbove
    std::shared_ptr<const ProxyDeformer> proxy;
    std::unique_ptr<LiveDrag> live;  // once the proxy or the full system is ready
    std::vector<glm::dmat4> handles;  // each handle's transform from rest, object space, as committed
  };
  // The session for e's current mesh, regions and options: the one there is or a new one (job started).
  Session* session_for(Entity e, Scene& scene);
  bool ready(Session& s);  // whether a drag can show frames (the proxy's or the full system's)
  enum class Region { Fixed, Handle, AnotherHandle };
  void set_region(Region kind, Scene& scene, CommandStack& commands);
  glm::dvec3 handle_rest_centre(const Session& s, int group) const;
  void follow(const Hand& hand, double yaw, const Scene& scene);  // H where the hand has taken it
  void show(Scene& scene);                                         // the live shape for H there

  DeformationOptions options_;
  std::vector<std::unique_ptr<Session>> sessions_;
  std::vector<std::string> notices_;
  std::string last_;  // the last thing done, for the panel
  // The drag under way: its session, the working copy shown, the palm where it began and H then.
  Session* dragging_ = nullptr;
  bool fist_ = false;
  MeshAssetPtr working_;
  glm::dvec3 grip_palm_{0.0};
  glm::dmat3 grip_frame_{1.0};
  glm::dmat4 grip_handle_{1.0};
  int grip_group_ = 0;  // which of the session's handles the fist holds
  double update_ms_ = 0;
};

}  // namespace airclay
