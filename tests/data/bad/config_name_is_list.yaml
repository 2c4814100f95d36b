name: [1, 2]
datasets: {generator: helix}
