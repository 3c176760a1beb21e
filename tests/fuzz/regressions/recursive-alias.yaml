.200# A "billion laughs" alias bomb: 10^10 nodes once expanded. It must fail fast, not hang.
a0: &a0 [x, x, x, x,  
d*a0, *a0, *a0, *a0, *a0,) *a *a0,  
d*a0, *a0, *a0, *a0, *a0,) *a0, *a0, *a0]
a2: &a2 