cube([40,40,4]); for(x=[0,36]) for(y=[0,36]) translate([x,y,-30]) cube([4,4,30]);
translate([0,36,4]) cube([40,4,40]);
