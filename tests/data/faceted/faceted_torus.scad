// faceted torus, 16 x 8 facets
rotate_extrude($fn=16) translate([20,0]) circle(r=6, $fn=8);
