#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "temp_path.hpp"
#include "fem/errors.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/q1.hpp"
#include "fem/quadrature.hpp"
#include "fem/structured_mesh.hpp"

using namespace asperity;

TEST(Quadrature, GaussIsExactToDegree2nMinus1) {
  for (int n = 1; n <= 6; ++n) {
    auto q = gauss_1d(n);
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += q.weights[size_t(i)] * std::pow(q.points[size_t(i)][0], p);
      EXPECT_NEAR(s, p % 2 ? 0.0 : 2.0 / (p + 1), 1e-14) << "n=" << n << " p=" << p;
    }
  }
  EXPECT_THROW(gauss_1d(7), UserError);
}

TEST(Q1, PartitionOfUnityAndGradients) {
  Eigen::Vector2d xi(0.3, -0.6);
  auto N = Q1<2>::values(xi);
  auto G = Q1<2>::reference_gradients(xi);
  EXPECT_NEAR(N.sum(), 1.0, 1e-15);
  EXPECT_NEAR(G.row(0).sum(), 0.0, 1e-15);
  const double h = 1e-6;
  for (int d = 0; d < 2; ++d) {
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e[d] = h;
    Eigen::Vector4d fd = (Q1<2>::values(xi + e) - Q1<2>::values(xi - e)) / (2 * h);
    EXPECT_NEAR((fd.transpose() - G.row(d)).norm(), 0.0, 1e-9);
  }
}

TEST(StructuredMesh, AreaBoundariesAndGrading) {
  StructuredQuadSpec s;
  s.corners = {Eigen::Vector2d(0, 0), Eigen::Vector2d(48, 44), Eigen::Vector2d(48, 60), Eigen::Vector2d(0, 44)};
  s.nx = 5;
  s.ny = 3;
  s.grading_x = 4;
  Mesh<2> m = make_structured_quad_mesh(s);
  EXPECT_EQ(m.n_nodes(), 24);
  EXPECT_EQ(m.n_cells(), 15);
  CellValues<2> cv(gauss<2>(2));
  double area = 0;
  for (int c = 0; c < m.n_cells(); ++c) {
    cv.reinit(cell_coords(m, c), c);
    for (int q = 0; q < cv.n_points(); ++q) area += cv.JxW(q);
  }
  EXPECT_NEAR(area, 0.5 * 48 * (44 + 16), 1e-10);  // trapezoid
  EXPECT_EQ(m.boundary("right").size(), 3u);
  EXPECT_EQ(m.boundary_nodes("left").size(), 4u);
  EXPECT_EQ(m.node_sets.at("top_right")[0], 23);
  auto x = graded_points(5, 4);
  EXPECT_NEAR((x[5] - x[4]) / (x[1] - x[0]), 4.0, 1e-12);
  EXPECT_THROW(m.boundary("middle"), UserError);
  StructuredQuadSpec cw = s;
  std::swap(cw.corners[1], cw.corners[3]);
  EXPECT_THROW(make_structured_quad_mesh(cw), UserError);
}

TEST(StructuredMesh, NormalsPointOutward) {
  Mesh<2> m = make_structured_quad_mesh(rectangle({0, 0}, {2, 1}, 4, 2));
  auto nodes = m.boundary_nodes("top");
  auto n = m.boundary_node_normals("top", nodes);
  for (const auto& v : n) EXPECT_NEAR((v - Eigen::Vector2d(0, 1)).norm(), 0, 1e-14);
  nodes = m.boundary_nodes("left");
  n = m.boundary_node_normals("left", nodes);
  for (const auto& v : n) EXPECT_NEAR((v - Eigen::Vector2d(-1, 0)).norm(), 0, 1e-14);
}

namespace {
std::string write(const std::string& name, const std::string& text) {
  std::string path = test_temp_path(name);
  std::ofstream(path) << text;
  return path;
}
// Two quads side by side, [0,2]x[0,1], with a clockwise second cell; physical groups for the left
// and right edges, the surface and one point.
const char* kTwoQuads = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
4
0 7 "probe"
1 1 "left"
1 2 "right"
2 3 "plate"
$EndPhysicalNames
$Entities
1 2 1 0
1 1 0 0 1 7
1 0 0 0 0 1 0 1 1 0
2 2 0 0 2 1 0 1 2 0
1 0 0 0 2 1 0 1 3 0
$EndEntities
$Nodes
1 6 1 6
2 1 0 6
1
2
3
4
5
6
0 0 0
1 0 0
2 0 0
0 1 0
1 1 0
2 1 0
$EndNodes
$Elements
4 5 1 5
0 1 15 1
1 2
1 1 1 1
2 1 4
1 2 1 1
3 3 6
2 1 3 2
4 1 2 5 4
5 2 5 6 3
$EndElements
)";
}  // namespace

TEST(GmshReader, PhysicalGroupsBecomeNamedSets) {
  Mesh<2> m = read_gmsh(write("two.msh", kTwoQuads));
  EXPECT_EQ(m.n_nodes(), 6);
  EXPECT_EQ(m.n_cells(), 2);
  EXPECT_EQ(m.subdomain_names, std::vector<std::string>{"plate"});
  EXPECT_EQ(m.boundary_nodes("left"), (std::vector<int>{0, 3}));
  EXPECT_EQ(m.boundary_nodes("right"), (std::vector<int>{2, 5}));
  EXPECT_EQ(m.node_sets.at("probe"), std::vector<int>{1});
  // The clockwise cell was reoriented: both have positive area now.
  CellValues<2> cv(gauss<2>(1));
  for (int c = 0; c < 2; ++c) EXPECT_NO_THROW(cv.reinit(cell_coords(m, c), c));
  // Outward normal of the right edge after reorientation.
  auto nodes = m.boundary_nodes("right");
  auto n = m.boundary_node_normals("right", nodes);
  EXPECT_NEAR(n[0].x(), 1.0, 1e-14);
}

TEST(GmshReader, ClearErrors) {
  auto message = [](const std::string& text) {
    try {
      read_gmsh(write("bad.msh", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string tri = kTwoQuads;
  tri.replace(tri.find("2 1 3 2"), 7, "2 1 2 2");
  EXPECT_NE(message(tri).find("triangles"), std::string::npos);
  EXPECT_NE(message(tri).find("RecombineAll"), std::string::npos);
  std::string v2 = kTwoQuads;
  v2.replace(v2.find("4.1 0 8"), 7, "2.2 0 8");
  EXPECT_NE(message(v2).find("version 2.2 is not supported"), std::string::npos);
  EXPECT_NE(message(v2).find(":2:"), std::string::npos) << message(v2);
  EXPECT_NE(message("hello").find("not a Gmsh"), std::string::npos);
  try {
    read_gmsh(test_temp_path("does_not_exist.msh"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open mesh file"), std::string::npos);
  }
}
