// capsule from 8-facet hulls of two spheres
hull() { sphere(r=8, $fn=8); translate([0,0,30]) sphere(r=8, $fn=8); }
