# The top level must be a mapping, not a list.
- aircraft
- condition
