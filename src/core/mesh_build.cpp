#include "core/mesh_build.hpp"

#include <sys/mman.h>

#include <OpenMesh/Core/System/omstream.hh>

#include <cstdint>
#include <limits>

#include "core/parallel.hpp"

namespace airclay {
namespace {

// The polygons' corners paired into edges before any goes into the mesh. Corner k is the halfedge
// from its vertex (faces.corners()[k]) to the next corner's in its face.
struct Pairing {
  HugeVector<int> out_start;  // per vertex: where its outgoing corners start (kept: the degrees)
  HugeVector<int> halfedge;   // per corner: its halfedge h, or ~h where its edge has no twin (a boundary)
  std::size_t edges = 0;
};

constexpr int kUnpaired = std::numeric_limits<int>::min();

// A corner's halfedge, and whether its edge is on the boundary (its other halfedge has no face).
int halfedge_of(const Pairing& p, int corner) { return p.halfedge[corner] < 0 ? ~p.halfedge[corner] : p.halfedge[corner]; }
bool on_boundary(const Pairing& p, int corner) { return p.halfedge[corner] < 0; }

// False where the polygons are not well formed (too few corners, a corner twice in one face, a vertex
// out of range) or an edge is used twice the same way. Edges are numbered in the order of their first
// corner, which is their halfedge 0 (its twin, or the boundary, halfedge 1): as add_face numbers them.
bool pair_corners(const PolygonFaces& faces, int vertices, Pairing& p) {
  const HugeVector<int>& from = faces.corners();
  const int corners = int(from.size());
  HugeVector<int> to(corners);  // per corner: the vertex its halfedge goes to
  HugeVector<int> last_face(vertices, -1);
  for (std::size_t f = 0, k = 0; f < faces.size(); ++f) {
    const auto c = faces[f];
    if (c.size() < 3) return false;
    for (std::size_t i = 0; i < c.size(); ++i, ++k) {
      const int u = c[i];
      if (u < 0 || u >= vertices || last_face[u] == int(f)) return false;
      last_face[u] = int(f);
      to[k] = c[(i + 1) % c.size()];
    }
  }
  p.out_start.assign(vertices + 1, 0);
  for (int u : from) ++p.out_start[u + 1];
  for (int v = 0; v < vertices; ++v) p.out_start[v + 1] += p.out_start[v];
  HugeVector<int> out_corners(corners);  // per vertex: its outgoing corners (a table, not a search)
  HugeVector<int>& fill = last_face;     // reused: where each vertex's next outgoing corner goes
  fill.assign(p.out_start.begin(), p.out_start.end() - 1);
  for (int k = 0; k < corners; ++k) out_corners[fill[from[k]]++] = k;
  HugeVector<int>().swap(last_face);
  p.halfedge.assign(corners, kUnpaired);
  for (int k = 0; k < corners; ++k) {
    const int u = from[k], v = to[k];
    for (int i = p.out_start[u]; i < p.out_start[u + 1]; ++i)
      if (out_corners[i] != k && to[out_corners[i]] == v) return false;  // an edge used twice alike
    if (p.halfedge[k] != kUnpaired) continue;  // its twin came first
    const int h = 2 * int(p.edges++);
    p.halfedge[k] = ~h;
    for (int i = p.out_start[v]; i < p.out_start[v + 1]; ++i)
      if (to[out_corners[i]] == u) {
        p.halfedge[k] = h;
        p.halfedge[out_corners[i]] = h + 1;
        break;
      }
  }
  return true;
}

// The whole 2 MiB pages inside [at, at + bytes), storage allocated and not yet touched.
void advise_huge_pages(const void* at, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = HugePageAllocator<char>::kHuge;
  const auto begin = reinterpret_cast<std::uintptr_t>(at);
  const std::uintptr_t end = begin + bytes;
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// A vector's reserved storage (reserve only allocates).
template <class T, class A>
void advise_huge_pages(const std::vector<T, A>& v) {
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// The edges' and faces' arrays on huge pages, reserved only now, with the pairing's tables freed:
// the two are not held at once. OpenMesh's own edge array (two halfedges of 16 bytes per edge: a
// million-face mesh's largest, 64 MiB) is private, but its storage is reachable through its first
// element once it has one: reserved, grown to one edge, advised, before the rest is written.
// Likewise its faces.
void reserve_edges_and_faces_on_huge_pages(Mesh& out, std::size_t edges, std::size_t faces) {
  if (edges == 0 || faces == 0) return;
  out.reserve(out.n_vertices(), edges, faces);  // the vertices' arrays were reserved and advised first
  advise_huge_pages(out.property(out.face_normals_pph()).data_vector());
  advise_huge_pages(out.property(out.halfedge_status_pph()).data_vector());
  advise_huge_pages(out.property(out.edge_status_pph()).data_vector());
  advise_huge_pages(out.property(out.face_status_pph()).data_vector());
  out.resize(out.n_vertices(), 1, 1);
  const auto& first_edge = out.edge(Mesh::EdgeHandle(0));
  const auto& first_face = out.face(Mesh::FaceHandle(0));
  advise_huge_pages(&first_edge, edges * sizeof first_edge);
  advise_huge_pages(&first_face, faces * sizeof first_face);
}

// Writes the faces, edges and boundary loops; false where a vertex's faces do not make one fan (two
// boundary gaps at it, or fans that only share it), which add_face would have to decide.
bool write_connectivity(Mesh& out, const PolygonFaces& faces, const Pairing& p) {
  const HugeVector<int>& from = faces.corners();
  const int corners = int(from.size());
  reserve_edges_and_faces_on_huge_pages(out, p.edges, faces.size());
  out.resize(out.n_vertices(), p.edges, faces.size());
  auto handle = [](int h) { return Mesh::HalfedgeHandle(h); };
  HugeVector<int> boundary_out(out.n_vertices(), -1);  // per vertex: its outgoing boundary halfedge
  HugeVector<int> first_out(out.n_vertices(), -1);  // per vertex: its first outgoing corner's halfedge
  for (std::size_t f = 0, k = 0; f < faces.size(); ++f) {
    const std::size_t first = k, n = faces[f].size();
    for (; k < first + n; ++k) {
      const int to = k + 1 < first + n ? from[k + 1] : from[first];
      const auto h = handle(halfedge_of(p, int(k)));
      if (first_out[from[k]] < 0) first_out[from[k]] = h.idx();
      out.set_vertex_handle(h, Mesh::VertexHandle(to));
      out.set_face_handle(h, Mesh::FaceHandle(int(f)));
      out.set_next_halfedge_handle(h, handle(halfedge_of(p, int(k + 1 < first + n ? k + 1 : first))));
      if (on_boundary(p, int(k))) {  // its twin, halfedge 1 of its edge, is on the boundary, from `to` back
        const auto b = out.opposite_halfedge_handle(h);
        out.set_vertex_handle(b, Mesh::VertexHandle(from[k]));
        int& at = boundary_out[to];
        if (at >= 0) return false;
        at = b.idx();
      }
    }
    // A face starts where add_face starts it: its halfedge runs from its last corner to its first.
    out.set_halfedge_handle(Mesh::FaceHandle(int(f)), handle(halfedge_of(p, int(k - 1))));
  }
  for (int k = 0; k < corners; ++k)
    if (on_boundary(p, k)) {
      const auto b = out.opposite_halfedge_handle(handle(halfedge_of(p, k)));
      const int next = boundary_out[from[k]];
      if (next < 0) return false;
      out.set_next_halfedge_handle(b, handle(next));
    }
  // A boundary vertex's halfedge is its boundary one (OpenMesh's is_boundary(vertex) reads it).
  for (int u = 0; u < int(out.n_vertices()); ++u) {
    const int degree = p.out_start[u + 1] - p.out_start[u];
    if (degree == 0) continue;
    const auto first = handle(boundary_out[u] >= 0 ? boundary_out[u] : first_out[u]);
    out.set_halfedge_handle(Mesh::VertexHandle(u), first);
    // One fan: turning round u from its first halfedge meets all the others.
    int seen = 0;
    auto at = first;
    do {
      ++seen;
      at = out.next_halfedge_handle(out.opposite_halfedge_handle(at));
    } while (at != first && seen <= degree + 1);
    if (seen != degree + (boundary_out[u] >= 0)) return false;
  }
  return true;
}

// Newell's normal, summed from the face's first corner as OpenMesh's calc_face_normal does (so the
// normals are update_normals' to the bit; tested). Not calc_face_normal itself: with its virtual call
// and circulators the whole build was 10-50 % slower at 28k faces and 5-30 % at 1M (BM_FacesInOnePass,
// the fastest of 3, the two binaries alternating three times). Read from the mesh's own halfedges,
// so that the polygon list can be freed first.
Vec3 face_normal(const Mesh& out, Mesh::FaceHandle f) {
  Vec3 n(0, 0, 0);
  const Mesh::HalfedgeHandle first = out.halfedge_handle(f);  // runs to the face's first corner
  Mesh::HalfedgeHandle h = first;
  do {
    const Mesh::HalfedgeHandle next = out.next_halfedge_handle(h);
    const Vec3& p = out.point(out.to_vertex_handle(h));
    const Vec3& q = out.point(out.to_vertex_handle(next));
    const Vec3 a = p - q, b = p + q;
    n += Vec3(a[1] * b[2], a[2] * b[0], a[0] * b[1]);
    h = next;
  } while (h != first);
  const double length = n.norm();
  return length != 0 ? n * (1.0 / length) : Vec3(0, 0, 0);
}

// The normals on all cores: each range writes only its own faces' or vertices'.
void write_normals(Mesh& out) {
  parallel_ranges(out.n_faces(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const auto face = Mesh::FaceHandle(int(f));
      out.set_normal(face, face_normal(out, face));
    }
  });
  parallel_ranges(out.n_vertices(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      const auto vertex = Mesh::VertexHandle(int(v));
      out.set_normal(vertex, out.calc_vertex_normal(vertex));  // its faces' normals summed, normalised
    }
  });
}

// A polygon add_face can be given: three or more corners, each a vertex, none twice (Debian builds
// OpenMesh with assertions, and add_face asserts on the others).
bool well_formed(const Mesh& out, std::span<const int> c) {
  if (c.size() < 3) return false;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] < 0 || c[i] >= int(out.n_vertices())) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (c[i] == c[j]) return false;
  }
  return true;
}

FacesAdded add_one_by_one(Mesh& out, const PolygonFaces& faces) {
  silence_openmesh_messages();
  out.reserve(out.n_vertices(), out.n_edges() + faces.corner_count() / 2, out.n_faces() + faces.size());
  bool all = true;
  std::vector<Mesh::VertexHandle> corners;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!well_formed(out, faces[f])) {
      all = false;
      continue;
    }
    corners.clear();
    for (int v : faces[f]) corners.push_back(Mesh::VertexHandle(v));
    all = out.add_face(corners).is_valid() && all;
  }
  out.update_normals();
  return all ? FacesAdded::OneByOne : FacesAdded::SomeRefused;
}

}  // namespace

void silence_openmesh_messages() {
  static const bool done = [] {
    omerr().disable();
    omlog().disable();
    return true;
  }();
  (void)done;
}

PolygonFaces polygon_faces_of(const Mesh& mesh) {
  PolygonFaces faces;
  faces.reserve(mesh.n_faces(), 2 * mesh.n_edges());
  std::vector<int> corners;
  for (auto f : mesh.faces()) {
    corners.clear();
    for (auto v : mesh.fv_range(f)) corners.push_back(v.idx());
    faces.add(corners);
  }
  return faces;
}

void reserve_vertices_on_huge_pages(Mesh& mesh, std::size_t vertices) {
  mesh.reserve(vertices, mesh.n_edges(), mesh.n_faces());
  advise_huge_pages(mesh.property(mesh.points_pph()).data_vector());
  advise_huge_pages(mesh.property(mesh.vertex_normals_pph()).data_vector());
  advise_huge_pages(mesh.property(mesh.vertex_status_pph()).data_vector());
}

namespace {

// `handed_over`, where given, is `faces` itself, freed once the connectivity is written.
FacesAdded add_faces(Mesh& out, const PolygonFaces& faces, PolygonFaces* handed_over) {
  if (out.n_faces() > 0 || out.n_edges() > 0) return add_one_by_one(out, faces);
  {
    Pairing p;
    if (pair_corners(faces, int(out.n_vertices()), p)) {
      if (write_connectivity(out, faces, p)) {
        p = Pairing();  // neither held beside the normals
        if (handed_over) *handed_over = PolygonFaces();
        write_normals(out);
        return FacesAdded::InOnePass;
      }
      // Undo the edges and faces written (rare: a vertex where fans meet); the vertices stay.
      std::vector<Vec3> points;
      for (auto v : out.vertices()) points.push_back(out.point(v));
      out.clean();
      for (const Vec3& q : points) out.add_vertex(q);
    }
  }
  return add_one_by_one(out, faces);
}

}  // namespace

FacesAdded add_polygon_faces(Mesh& out, const PolygonFaces& faces) { return add_faces(out, faces, nullptr); }

FacesAdded add_polygon_faces(Mesh& out, PolygonFaces&& faces) { return add_faces(out, faces, &faces); }

}  // namespace airclay
