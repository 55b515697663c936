$fn=20; for(i=[0:3]) for(j=[0:3]) translate([i*12,j*12,0]) sphere(r=5+i+j*0.5);
