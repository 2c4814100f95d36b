name: wrong_types
datasets: [{generator: helix}]
options: {tolerance_mm: fast}
