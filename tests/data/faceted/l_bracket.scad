// L bracket with a fillet-free bend, two slots and a 12-facet round hole
difference() { union() { cube([40,30,4]); cube([4,30,30]); }
  translate([20,15,-1]) cylinder(r=4, h=6, $fn=12);
  translate([-1,8,14]) cube([6,4,10]); translate([-1,18,14]) cube([6,4,10]); }
