// hex nut: hexagonal prism, chamfered, with a 16-facet bore
difference() { intersection() { cylinder(r=10, h=8, $fn=6); translate([0,0,4]) cylinder(r1=14, r2=6, h=8, center=true, $fn=36); }
  translate([0,0,-1]) cylinder(r=5, h=10, $fn=16); }
