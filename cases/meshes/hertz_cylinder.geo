// Lower half of a cylinder of radius 1 centred at (0, 1), touching y = 0 at the origin; fine
// quadrilaterals near the contact point. Regenerate: gmsh hertz_cylinder.geo -2 -format msh41 -o hertz_cylinder.msh
fine = 0.012; coarse = 0.12;
Point(1) = {0, 1, 0, coarse};
Point(2) = {-1, 1, 0, coarse};
Point(3) = {0, 0, 0, fine};
Point(4) = {1, 1, 0, coarse};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Line(3) = {4, 1};
Line(4) = {1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Field[1] = Distance; Field[1].PointsList = {3};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = fine; Field[2].SizeMax = coarse;
Field[2].DistMin = 0.15; Field[2].DistMax = 0.8;
Background Field = 2;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Mesh.RecombineAll = 1; Mesh.Algorithm = 6; Mesh.RecombinationAlgorithm = 1; Mesh.ElementOrder = 1;
Mesh.SubdivisionAlgorithm = 1;
Physical Curve("arc") = {1, 2};
Physical Curve("top") = {3, 4};
Physical Point("centre") = {1};
Physical Surface("cylinder") = {1};
Mesh.Binary = 0;
