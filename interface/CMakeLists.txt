# interface: see the component's README section in docs/.
