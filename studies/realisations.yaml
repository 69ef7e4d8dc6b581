title: Stochastic realisations of the SM baseline
base: SM
varies: seed (the random grain sizes)
figures: [fig18, fig24]
cases:
  seed1: {seed: 1}
  seed2: {seed: 2}
  seed3: {seed: 3}
  seed4: {seed: 4}
  seed5: {seed: 5}
smoke: [seed1, seed2]
