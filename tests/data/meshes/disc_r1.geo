// Disc of radius 1 in the plane z = 0, triangles: the two-dimensional mesh of the tests.
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 1, 1};
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
Physical Surface("section", 1) = {1};
