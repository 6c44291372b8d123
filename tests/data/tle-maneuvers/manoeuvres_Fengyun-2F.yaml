SATCAT number: 38049
manoeuvre_timestamps:
- 2014-01-24 15:30:00
- 2014-03-07 16:30:00
- 2014-04-25 16:30:00
name: Fengyun-2F
