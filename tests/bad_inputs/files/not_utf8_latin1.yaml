name: latin1
# café
