// The only translation unit that includes CGAL's Mesh_2.
#include "cgal/triangulate_domain.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <map>
#include <set>

#include "core/deadline.h"
#include "core/edge_key.h"
#include "core/errors.h"

namespace qc::cgal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexInfo {
  int id = -1;
  /// The vertex's lifted point, computed once: refinement tests each triangle, and so each
  /// vertex, many times, and a lift may be a Newton projection onto a quadric.
  bool has_lift = false;
  Vec3 lift{0, 0, 0};
};
using Vinfo = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K, Vinfo>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Point = K::Point_2;

const Vec3& lifted(const std::function<Vec3(const Vec2&)>& lift, CDT::Vertex_handle v) {
  VertexInfo& info = v->info();
  if (!info.has_lift) info.lift = lift({v->point().x(), v->point().y()}), info.has_lift = true;
  return info.lift;
}

/// Delaunay_mesh_size_criteria_2 with the size measured between lifted points.
class LiftedCriteria : public CGAL::Delaunay_mesh_size_criteria_2<CDT> {
 public:
  using Base = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
  using Quality = Base::Quality;

  LiftedCriteria(double shape_bound, double max_edge, const std::function<Vec3(const Vec2&)>* lift)
      : CGAL::Delaunay_mesh_criteria_2<CDT>(shape_bound),
        Base(shape_bound, 0),
        max_edge_(max_edge),
        lift_(lift) {}

  class Is_bad : public Base::Is_bad {
   public:
    Is_bad(double shape_bound, double max_edge, const std::function<Vec3(const Vec2&)>* lift,
           const K& traits)
        : Base::Is_bad(shape_bound, 0, traits), sq_bound_(max_edge * max_edge), lift_(lift) {}

    CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
      return Base::Is_bad::operator()(q);
    }

    CGAL::Mesh_2::Face_badness operator()(const CDT::Face_handle& fh, Quality& q) const {
      const Point& pa = fh->vertex(0)->point();
      const Point& pb = fh->vertex(1)->point();
      const Point& pc = fh->vertex(2)->point();
      q.second = 0;
      if (sq_bound_ > 0) {
        const Vec3 &a = lifted(*lift_, fh->vertex(0)), &b = lifted(*lift_, fh->vertex(1)),
                   &c = lifted(*lift_, fh->vertex(2));
        auto d2 = [](const Vec3& x, const Vec3& y) {
          const Vec3 e = x - y;
          return dot(e, e);
        };
        const double longest = std::max({d2(a, b), d2(b, c), d2(c, a)});
        q.second = longest / sq_bound_;
        if (q.size() > 1) {
          q.first = 1;
          return CGAL::Mesh_2::IMPERATIVELY_BAD;
        }
      }
      const double a2 = CGAL::squared_distance(pb, pc), b2 = CGAL::squared_distance(pc, pa),
                   c2 = CGAL::squared_distance(pa, pb);
      double l[3] = {a2, b2, c2};
      std::sort(l, l + 3);
      const double area = 2 * CGAL::area(pa, pb, pc);
      q.first = l[1] > 0 ? (area * area) / (l[2] * l[1]) : 0;
      return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double sq_bound_;
    const std::function<Vec3(const Vec2&)>* lift_;
  };

  Is_bad is_bad_object() const { return Is_bad(this->bound(), max_edge_, lift_, this->traits); }

 private:
  double max_edge_;
  const std::function<Vec3(const Vec2&)>* lift_;
};

}  // namespace

DomainTriangulation triangulate_domain(const Domain& domain,
                                       const std::function<Vec3(const Vec2&)>& lift,
                                       const RefineCriteria& criteria,
                                       const ComponentFilter& filter) {
  CDT cdt;
  std::vector<CDT::Vertex_handle> handles;
  handles.reserve(domain.points.size());
  for (std::size_t i = 0; i < domain.points.size(); ++i) {
    const Vec2& p = domain.points[i];
    QC_CHECK(std::isfinite(p[0]) && std::isfinite(p[1]), "non-finite domain point");
    if ((i & 1023) == 1023) check_deadline("cut");
    CDT::Vertex_handle v = cdt.insert(Point(p[0], p[1]));
    if (v->info().id < 0) v->info().id = static_cast<int>(i);
    handles.push_back(v);
  }
  for (std::size_t i = 0; i < domain.segments.size(); ++i) {
    const auto& s = domain.segments[i];
    if ((i & 1023) == 1023) check_deadline("cut");
    if (handles[s[0]] != handles[s[1]]) cdt.insert_constraint(handles[s[0]], handles[s[1]]);
  }

  // Even–odd nesting by the boundary segments, found on the unrefined triangulation: one seed
  // per component (bounded by any constraint) that lies inside.
  std::set<std::pair<int, int>> boundary_pairs;
  for (std::size_t i = 0; i < domain.segments.size(); ++i)
    if (i >= domain.is_boundary.size() || domain.is_boundary[i]) {
      const int a = handles[domain.segments[i][0]]->info().id,
                b = handles[domain.segments[i][1]]->info().id;
      boundary_pairs.insert(edge_key(a, b));
    }
  auto is_boundary_edge = [&](CDT::Face_handle f, int k) {
    const int a = f->vertex(CDT::cw(k))->info().id, b = f->vertex(CDT::ccw(k))->info().id;
    if (a < 0 || b < 0) return true;  // a vertex made where two segments cross
    return boundary_pairs.count(edge_key(a, b)) > 0;
  };
  std::map<CDT::Face_handle, int> parity;
  std::vector<CDT::Face_handle> stack;
  for (CDT::All_faces_iterator f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if (cdt.is_infinite(f)) parity[f] = 0, stack.push_back(f);
  // Breadth by layers: faces reached without crossing a boundary segment keep the parity.
  std::vector<CDT::Face_handle> next;
  while (!stack.empty()) {
    while (!stack.empty()) {
      CDT::Face_handle f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        CDT::Face_handle g = f->neighbor(k);
        if (parity.count(g)) continue;
        if (cdt.is_constrained({f, k}) && is_boundary_edge(f, k)) {
          next.push_back(g);
          continue;
        }
        parity[g] = parity[f];
        stack.push_back(g);
      }
    }
    for (CDT::Face_handle g : next) {
      if (parity.count(g)) continue;
      // The neighbour across a boundary edge that put g here has the other parity.
      int p = -1;
      for (int k = 0; k < 3 && p < 0; ++k) {
        auto it = parity.find(g->neighbor(k));
        if (it != parity.end() && cdt.is_constrained({g, k}) && is_boundary_edge(g, k))
          p = 1 - it->second;
      }
      parity[g] = p < 0 ? 0 : p;
      stack.push_back(g);
    }
    next.clear();
  }
  // One seed per meshed component (components are bounded by every constraint).
  std::vector<Point> seeds;
  std::set<CDT::Face_handle> seen;
  for (CDT::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (seen.count(f)) continue;
    std::vector<CDT::Face_handle> component{f}, st{f};
    seen.insert(f);
    while (!st.empty()) {
      CDT::Face_handle g = st.back();
      st.pop_back();
      for (int k = 0; k < 3; ++k) {
        CDT::Face_handle h = g->neighbor(k);
        if (cdt.is_infinite(h) || seen.count(h) || cdt.is_constrained({g, k})) continue;
        seen.insert(h);
        st.push_back(h);
        component.push_back(h);
      }
    }
    // Nesting by area majority (a component's faces all have the same parity unless crossing
    // segments confused the walk).
    double odd = 0, even = 0;
    std::vector<std::pair<double, Point>> by_area;
    for (CDT::Face_handle g : component) {
      const double a =
          std::abs(CGAL::area(g->vertex(0)->point(), g->vertex(1)->point(), g->vertex(2)->point()));
      (parity[g] == 1 ? odd : even) += a;
      by_area.push_back(
          {a, CGAL::centroid(g->vertex(0)->point(), g->vertex(1)->point(), g->vertex(2)->point())});
    }
    std::sort(by_area.begin(), by_area.end(),
              [](const auto& x, const auto& y) { return x.first > y.first; });
    const bool nesting = odd > even;
    bool mesh_it = nesting;
    if (filter) {
      std::vector<Vec2> samples;
      for (std::size_t i = 0; i < by_area.size() && i < 16; ++i)
        samples.push_back({by_area[i].second.x(), by_area[i].second.y()});
      mesh_it = filter(samples, nesting);
    }
    if (mesh_it) seeds.push_back(by_area.front().second);
  }
  CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, LiftedCriteria> mesher(
      cdt, LiftedCriteria(criteria.shape_bound, criteria.max_edge, &lift));
  mesher.set_seeds(seeds.begin(), seeds.end(), true);
  mesher.init();
  for (std::size_t step = 1;
       !mesher.is_refinement_done() && cdt.number_of_vertices() < criteria.max_points; ++step) {
    mesher.step_by_step_refine_mesh();
    if ((step & 1023) == 0) check_deadline("cut");
  }

  DomainTriangulation out;
  out.points = domain.points;
  out.input_vertex.resize(domain.points.size());
  for (std::size_t i = 0; i < handles.size(); ++i) out.input_vertex[i] = handles[i]->info().id;
  for (CDT::Finite_vertices_iterator v = cdt.finite_vertices_begin();
       v != cdt.finite_vertices_end(); ++v)
    if (v->info().id < 0 || v->info().id >= static_cast<int>(domain.points.size())) {
      v->info().id = static_cast<int>(out.points.size());
      out.points.push_back({v->point().x(), v->point().y()});
    }
  for (CDT::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain())
      out.triangles.push_back(
          {f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id});
  return out;
}

}  // namespace qc::cgal
