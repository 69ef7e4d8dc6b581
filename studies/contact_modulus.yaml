title: Contact modulus Ec
base: C6
varies: material.contact_modulus_Pa
figures: [fig03]
cases:
  Ec_3GPa: {material: {contact_modulus_Pa: 3.0e9}}
  Ec_0p3GPa: {}
  Ec_0p03GPa: {material: {contact_modulus_Pa: 3.0e7}}
smoke: [Ec_0p03GPa]
