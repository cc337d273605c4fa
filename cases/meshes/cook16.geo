// Cook's membrane, 16 x 16 transfinite quadrilaterals. Regenerate cook16.msh with:
//   gmsh cook16.geo -2 -format msh41 -o cook16.msh
Point(1) = {0, 0, 0};
Point(2) = {48, 44, 0};
Point(3) = {48, 60, 0};
Point(4) = {0, 44, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 17;
Transfinite Surface{1};
Recombine Surface{1};
Physical Curve("left") = {4};
Physical Curve("right") = {2};
Physical Curve("bottom") = {1};
Physical Curve("top") = {3};
Physical Point("tip") = {3};
Physical Surface("membrane") = {1};
Mesh.Binary = 0;
