name: wrong_types
datasets: [{generator: helix}]
sweep: {axes: {tolerance_mm: yes}}
