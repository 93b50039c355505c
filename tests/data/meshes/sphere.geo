// Sphere of radius 1 about the origin, with its skin as a physical surface (id 2), for the
// geometry tests.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Mesh.MeshSizeMin = 0.15;
Mesh.MeshSizeMax = 0.15;
Physical Volume("ball", 1) = {1};
Physical Surface("skin", 2) = {1};
