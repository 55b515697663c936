// A revolved profile: cylinder, cone, narrower cylinder. Expected: 2 plane, 2 elliptic_cylinder, 1 elliptic_cone.
$fn = 72;
rotate_extrude() polygon([[0, 0], [8, 0], [8, 10], [4, 16], [4, 24], [0, 24]]);
