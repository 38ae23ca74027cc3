# regression: nested aliases ("billion laughs", 9^12 paths through 100 nodes); the duplicate-key walk
# visited every path and never finished. Now each collection is checked once: unknown key 'a'.
name: t
a: &a [x, x, x, x, x, x, x, x, x]
b1: &b1 [*a, *a, *a, *a, *a, *a, *a, *a, *a]
b2: &b2 [*b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1]
b3: &b3 [*b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2]
b4: &b4 [*b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3]
b5: &b5 [*b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4]
b6: &b6 [*b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5]
b7: &b7 [*b6, *b6, *b6, *b6, *b6, *b6, *b6, *b6, *b6]
b8: &b8 [*b7, *b7, *b7, *b7, *b7, *b7, *b7, *b7, *b7]
b9: &b9 [*b8, *b8, *b8, *b8, *b8, *b8, *b8, *b8, *b8]
b10: &b10 [*b9, *b9, *b9, *b9, *b9, *b9, *b9, *b9, *b9]
b11: &b11 [*b10, *b10, *b10, *b10, *b10, *b10, *b10, *b10, *b10]
vessels:
  - name: v
