name: .hidden
