# a list is not a case
- 1
- 2
