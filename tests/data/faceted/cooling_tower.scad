// hyperboloid cooling tower: x^2/a^2 - z^2/c^2 = 1, solid with flat ends
$fn=120;
a=20; c=30;
rotate_extrude() polygon(concat([[0,-40]], [for (z=[-40:2:40]) [a*sqrt(1+z*z/(c*c)), z]], [[0,40]]));
