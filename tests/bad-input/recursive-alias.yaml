# An alias inside its own anchor: yaml-cpp builds a cyclic graph. It must fail cleanly, not overflow the stack.
name: &x [1, *x]
