# expect: 8:5: junk[1]: alias *loop refers to a collection that contains it (a self-reference)
# A list that holds itself: expanding it never ends.
kind: object
name: self_reference
description: a list holding itself
junk: &loop
  - 1
  - *loop
