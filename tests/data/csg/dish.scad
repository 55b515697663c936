// A paraboloid dish z = r²/20, closed by a flat top. Expected: 1 plane, 1 elliptic_paraboloid.
$fn = 72;
rotate_extrude() polygon(concat([for (i = [0:24]) [10 * i / 24, pow(10 * i / 24, 2) / 20]], [[0, 5]]));
