// Expected: 1 plane (bottom), 1 cone (top, 2 degrees from flat), 2 cylinder (hole, rim).
rotate_extrude($fn=96) polygon([[20,0],[75,0],[75,2],[20,2+55*tan(2)]]);
