$schema: "https://json-schema.org/draft/2020-12/schema"
description: triax-dem workflow configuration
type: object
properties:
  scale:
    type: string
    enum: [smoke, fast, paper, exact]
    default: smoke
    description: scale of the runs behind `all` and the study targets
  triax:
    type: string
    default: build/solver/triax
    description: path of the solver executable
  threads_per_run:
    type: integer
    minimum: 1
    default: 1
    description: OpenMP threads of each simulation job
additionalProperties: false
