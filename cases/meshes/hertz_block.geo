// Block [-2, 2] x [-2, 0], fine quadrilaterals near the origin where the cylinder touches.
// Regenerate: gmsh hertz_block.geo -2 -format msh41 -o hertz_block.msh
fine = 0.012; coarse = 0.25;
Point(1) = {-2, -2, 0, coarse};
Point(2) = {2, -2, 0, coarse};
Point(3) = {2, 0, 0, coarse};
Point(4) = {0, 0, 0, fine};
Point(5) = {-2, 0, 0, coarse};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 1};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Field[1] = Distance; Field[1].PointsList = {4};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = fine; Field[2].SizeMax = coarse;
Field[2].DistMin = 0.15; Field[2].DistMax = 1.2;
Background Field = 2;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Mesh.RecombineAll = 1; Mesh.Algorithm = 6; Mesh.RecombinationAlgorithm = 1; Mesh.ElementOrder = 1;
Mesh.SubdivisionAlgorithm = 1;
Physical Curve("bottom") = {1};
Physical Curve("right") = {2};
Physical Curve("top") = {3, 4};
Physical Curve("left") = {5};
Physical Surface("block") = {1};
Mesh.Binary = 0;
