title: Loading speed
base: C6
varies: loading.speed_m_s
figures: [fig04]
cases:
  v100mm_s: {loading: {speed_m_s: 0.1}}
  v10mm_s: {}
  v1mm_s: {loading: {speed_m_s: 0.001}}
smoke: [v100mm_s, v10mm_s]
